// Signed distance primitives and SARDF operations: distances in closed form, and the
// operations reducing to max / min away from their blending zones.
#include <gtest/gtest.h>

#include <cmath>

#include "call.h"

namespace hfvox::lib::testing {
namespace {

const std::vector<double> kO = {0, 0, 0};

TEST(DistancePrimitives, AreSignedEuclideanDistances) {
  EXPECT_NEAR(Call("hfdtorusz").array({5, 0, 0}).array(kO).scalar(3).scalar(1).run(), -1.0, 1e-15);
  EXPECT_NEAR(Call("hfdtorusz").array({3, 0, 0.25}).array(kO).scalar(3).scalar(1).run(), 0.75, 1e-15);
  EXPECT_NEAR(Call("hfdtorusx").array({0, 0, 6}).array(kO).scalar(3).scalar(1).run(), -2.0, 1e-15);
  EXPECT_NEAR(Call("hfdtorusy").array({0, 0, 6}).array(kO).scalar(3).scalar(1).run(), -2.0, 1e-15);
  EXPECT_NEAR(Call("hfdcylinder").array({3, 4, 7}).array(kO).array({0, 0, 2}).scalar(2).run(), -3.0, 1e-15);
  // Cone of half-angle 45 degrees (R = 1): the point (0, 1, 0) is 1/sqrt(2) from the mantle.
  EXPECT_NEAR(Call("hfdconex").array({0, 1, 0}).array(kO).scalar(1).run(), -std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(Call("hfdconey").array({2, 2, 0}).array(kO).scalar(1).run(), 0.0, 1e-15);
  EXPECT_NEAR(Call("hfdconez").array({0, 0, 1}).array(kO).scalar(1).run(), std::sqrt(0.5), 1e-15);
}

TEST(DEllipsoid, OfASphereIsTheRadiusMinusTheDistanceToTheCentre) {
  for (const std::vector<double>& x : {std::vector<double>{3, 0, 0}, {0.5, 0.5, 0.5}, {-4, 2, 1}}) {
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    EXPECT_NEAR(Call("hfdellipsoid").array(x).array(kO).scalar(2).scalar(2).scalar(2).run(), 2 - r, 1e-6);
  }
  EXPECT_NEAR(Call("hfdellipsoid").array({0, 0, 5}).array(kO).scalar(1).scalar(2).scalar(3).run(), -2.0, 1e-6);
}

TEST(DUniAndDInt, AreMaxAndMinOutsideTheBlendZones) {
  // Opposite signs: max / min exactly.
  EXPECT_EQ(Call("hfduni").scalar(2).scalar(-1).scalar(0.5).scalar(0.3).run(), 2.0);
  EXPECT_EQ(Call("hfdint").scalar(2).scalar(-1).scalar(0.5).scalar(0.3).run(), -1.0);
  // hfDSub(f1, f2) = hfDInt(f1, -f2).
  EXPECT_EQ(Call("hfdsub").scalar(2).scalar(1).scalar(0.5).scalar(0.3).run(),
            Call("hfdint").scalar(2).scalar(-1).scalar(0.5).scalar(0.3).run());
  // Both arguments (almost) zero: 0.
  EXPECT_EQ(Call("hfduni").scalar(0).scalar(0).scalar(0.5).scalar(0.3).run(), 0.0);
}

TEST(DUni, RoundsTheCornerOutsideBothWithARadiusRBlendDualToDInt) {
  // Outside both objects (third quadrant) within the blend radius the union adds material:
  // above max, below 0; far from the corner it is max again. The bounded blend of the union in
  // the third quadrant mirrors the intersection's in the first: DUni(-a, -b) = -DInt(a, b).
  for (double y : {-0.25, -0.2, -0.5}) {
    const double f = Call("hfduni").scalar(-0.2).scalar(y).scalar(1.0).scalar(0.3).run();
    EXPECT_GT(f, std::max(-0.2, y)) << y;
    EXPECT_LT(f, 0.0) << y;
    EXPECT_DOUBLE_EQ(f, -Call("hfdint").scalar(0.2).scalar(-y).scalar(1.0).scalar(0.3).run());
  }
  EXPECT_DOUBLE_EQ(Call("hfduni").scalar(-0.2).scalar(-3.0).scalar(1.0).scalar(0.3).run(), -0.2);
}

TEST(DBlends, AreMaxAndMinFarFromTheDiagonalAndCircularNearIt) {
  EXPECT_EQ(Call("hfdblenduni").scalar(3).scalar(0).scalar(1).run(), 3.0);
  EXPECT_EQ(Call("hfdblendint").scalar(3).scalar(0).scalar(1).run(), 0.0);
  // On the diagonal f1 = f2 = 0 the circle of radius r about (r, r) gives d = r - r/sqrt(2)... for the
  // union: the smallest d with (f1 - d)^2 + (f2 - d)^2 = ... ; check the quadratic directly.
  const double xt = 0.2, yt = 0.1, r = 0.5;
  const double b = -2 * xt - 4 * r - 2 * yt, c = xt * xt + yt * yt + r * r + 2 * xt * r + 2 * yt * r;
  EXPECT_NEAR(Call("hfdblenduni").scalar(xt).scalar(yt).scalar(r).run(), (-b - std::sqrt(b * b - 8 * c)) / 4, 1e-15);
  EXPECT_GT(Call("hfdblenduni").scalar(0).scalar(0).scalar(1).run(), 0.0);
  EXPECT_LT(Call("hfdblendint").scalar(0).scalar(0).scalar(1).run(), 0.0);
}

}  // namespace
}  // namespace hfvox::lib::testing
