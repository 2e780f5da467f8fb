// Implicit primitives, blobs and blends: known points (surface f = 0, inside > 0, outside < 0),
// closed forms and symmetries.
#include <gtest/gtest.h>

#include <cmath>

#include "call.h"

namespace hfvox::lib::testing {
namespace {

const std::vector<double> kC = {1.0, -2.0, 0.5};

double at(const char* name, std::vector<double> x, std::vector<double> scalars) {
  Call c(name);
  c.array(std::move(x)).array(kC);
  for (double s : scalars) c.scalar(s);
  return c.run();
}

TEST(Sphere, IsZeroOnTheSurfacePositiveInsideNegativeOutside) {
  EXPECT_DOUBLE_EQ(at("hfsphere", {1.0, -2.0, 2.5}, {2.0}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfsphere", {1.0, -2.0, 0.5}, {2.0}), 4.0);
  EXPECT_DOUBLE_EQ(at("hfsphere", {4.0, -2.0, 0.5}, {2.0}), -5.0);
}

TEST(Ellipsoid, IsOneAtTheCentreAndZeroAtTheHalfAxes) {
  EXPECT_DOUBLE_EQ(at("hfellipsoid", kC, {1, 2, 3}), 1.0);
  EXPECT_DOUBLE_EQ(at("hfellipsoid", {2.0, -2.0, 0.5}, {1, 2, 3}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfellipsoid", {1.0, 0.0, 0.5}, {1, 2, 3}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfellipsoid", {1.0, -2.0, 3.5}, {1, 2, 3}), 0.0);
}

TEST(Ellipsoid, AZeroHalfAxisIsAModelErrorWithTheOriginalsValue) {
  Call c("hfellipsoid");
  c.array({0, 0, 0}).array(kC).scalar(1).scalar(0).scalar(1);
  EXPECT_EQ(c.run(), -1111111111111.0);
  EXPECT_TRUE(c.raised());
  EXPECT_EQ(c.error_kind(), ErrorKind::Model);
}

TEST(Cylinders, IgnoreTheirAxisCoordinate) {
  EXPECT_DOUBLE_EQ(at("hfcylinderx", {100, -2, 1.5}, {1}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfcylindery", {1, 100, 1.5}, {1}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfcylinderz", {2, -2, 100}, {1}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfcylinderz", {1, -2, 100}, {1}), 1.0);
  EXPECT_DOUBLE_EQ(at("hfellcylx", {9, -2, 3.5}, {2, 3}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfellcyly", {3, 9, 0.5}, {2, 3}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfellcylz", {1, 1, 9}, {2, 3}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfellcylz", {3, -2, 9}, {2, 3}), 0.0);
}

TEST(Tori, AreZeroOnTheTubeAndPositiveOnItsCoreCircle) {
  // R = 3, r0 = 1: the core circle at distance 3 from the axis.
  EXPECT_DOUBLE_EQ(at("hftorusz", {4, -2, 0.5}, {3, 1}), 1.0);
  EXPECT_DOUBLE_EQ(at("hftorusz", {5, -2, 0.5}, {3, 1}), 0.0);
  EXPECT_DOUBLE_EQ(at("hftorusz", {4, -2, 1.5}, {3, 1}), 0.0);
  EXPECT_DOUBLE_EQ(at("hftorusx", {1, 1, 0.5}, {3, 1}), 1.0);
  EXPECT_DOUBLE_EQ(at("hftorusy", {1, -2, 3.5}, {3, 1}), 1.0);
  EXPECT_LT(at("hftorusz", kC, {3, 1}), 0.0) << "the hole";
}

TEST(Block, IsZeroOnItsFacesPositiveInsideNegativeOutside) {
  // vertex kC, edges 2, 3, 4.
  EXPECT_GT(at("hfblock", {2, -0.5, 2.5}, {2, 3, 4}), 0.0);
  EXPECT_NEAR(at("hfblock", {1, -0.5, 2.5}, {2, 3, 4}), 0.0, 1e-15);
  EXPECT_NEAR(at("hfblock", {3, 1, 4.5}, {2, 3, 4}), 0.0, 1e-15);
  EXPECT_LT(at("hfblock", {3.5, -0.5, 2.5}, {2, 3, 4}), 0.0);
  Call neg("hfblock");
  neg.array({0, 0, 0}).array(kC).scalar(-1).scalar(1).scalar(1);
  EXPECT_EQ(neg.run(), -1111111111111.0);
  EXPECT_TRUE(neg.raised());
}

TEST(Superell, WithUnitExponentsIsTheEllipsoid) {
  for (const std::vector<double>& x : {std::vector<double>{1.3, -1.0, 1.0}, {0, 0, 0}, {3, 1, -2}}) {
    EXPECT_NEAR(at("hfsuperell", x, {1, 2, 3, 1, 1}), at("hfellipsoid", x, {1, 2, 3}), 1e-14);
  }
  EXPECT_NEAR(at("hfsuperell", {2, -2, 0.5}, {1, 2, 3, 0.3, 2.5}), 0.0, 1e-15) << "half-axis ends stay on the surface";
}

TEST(Cones, AreZeroOnTheirMantleAndPositiveInsideTheDoubleCone) {
  // R = 0.5: radius 0.5 at distance 1 along the axis.
  EXPECT_DOUBLE_EQ(at("hfconex", {2, -1.5, 0.5}, {0.5}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfconey", {1.5, -1, 0.5}, {0.5}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfconez", {1, -1.5, 1.5}, {0.5}), 0.0);
  EXPECT_GT(at("hfconez", {1, -2, -5}, {0.5}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfellconez", {1.5, -2, 1.5}, {0.5, 2}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfellconex", {2, -2, 2.5}, {0.5, 2}), 0.0);
  EXPECT_DOUBLE_EQ(at("hfellconey", {1, -1, 2.5}, {0.5, 2}), 0.0);
  Call zero("hfconex");
  zero.array({0, 0, 0}).array(kC).scalar(0);
  EXPECT_TRUE(std::isfinite(zero.run()));
  EXPECT_TRUE(zero.raised());
}

TEST(Sawtooth, IsTheTruncatedFourierSeries) {
  const double t = 0.13, a = 2.0, f = 1.5;
  double ref = 0.5;
  for (int k = 1; k < 5; ++k) ref -= std::sin(2 * M_PI * k * f * t) / k;
  ref *= 2 / (a * M_PI);
  EXPECT_NEAR(Call("hfsawtooth").scalar(t).scalar(5).scalar(a).scalar(f).run(), ref, 1e-15);
  EXPECT_EQ(Call("hfsawtooth").scalar(t).scalar(1).scalar(a).scalar(f).run(), 0.0);
}

TEST(Blobby, IsTheSumOfGaussiansMinusThreshold) {
  const double f = Call("hfblobby").array({1, 0, 0}).array({0, 2}).array({0, 0}).array({0, 0}).array({1, 0.5}).array({2, 3})
                       .scalar(0.7).run();
  EXPECT_NEAR(f, 2 * std::exp(-1.0) + 3 * std::exp(-0.5) - 0.7, 1e-15);
}

TEST(Metaball, FollowsNishimurasPiecewiseKernel) {
  auto mb = [](double r) {
    return Call("hfmetaball").array({r, 0, 0}).array({0}).array({0}).array({0}).array({2.0}).array({3.0}).scalar(0).run();
  };
  EXPECT_DOUBLE_EQ(mb(0), 2.0);
  EXPECT_NEAR(mb(0.5), 2 * (1 - 3 * 0.25 / 9), 1e-15);
  EXPECT_NEAR(mb(2.0), 1.5 * 2 * (1 - 2.0 / 3) * (1 - 2.0 / 3), 1e-15);
  EXPECT_NEAR(mb(1.0 - 1e-12), mb(1.0 + 1e-12), 1e-10) << "continuous at d/3";
  EXPECT_EQ(mb(3.5), 0.0);
}

TEST(Soft, IsOneAtTheCentreAndZeroAtTheRadiusOfInfluence) {
  auto soft = [](double r, double d) {
    return Call("hfsoft").array({0, r, 0}).array({0}).array({0}).array({0}).array({d}).scalar(0).run();
  };
  EXPECT_DOUBLE_EQ(soft(0, 2), 1.0);
  EXPECT_NEAR(soft(2, 2), 0.0, 1e-15);
  EXPECT_EQ(soft(2.1, 2), 0.0);
  EXPECT_EQ(soft(0, 0), 1.0) << "the kernel's limit at a zero radius, not 0/0";
}

TEST(Blends, WithZeroDisplacementAreTheRFunctions) {
  for (double f1 : {-2.0, -0.3, 0.0, 0.5, 3.0})
    for (double f2 : {-1.0, 0.0, 0.7}) {
      EXPECT_DOUBLE_EQ(Call("hfblenduni").scalar(f1).scalar(f2).scalar(0).scalar(1).scalar(1).run(),
                       f1 + f2 + std::sqrt(f1 * f1 + f2 * f2));
      EXPECT_DOUBLE_EQ(Call("hfblendint").scalar(f1).scalar(f2).scalar(0).scalar(1).scalar(1).run(),
                       f1 + f2 - std::sqrt(f1 * f1 + f2 * f2));
    }
}

TEST(Blends, AddTheDisplacementWithTheOriginalsSumOfSquares) {
  const double f1 = 0.3, f2 = -0.2, a0 = 0.5, a1 = 2, a2 = 4;
  const double disp = a0 / (1 + (f1 / a1) * (f1 / a1) + (f2 / a2) * (f2 / a2));
  EXPECT_NEAR(Call("hfblenduni").scalar(f1).scalar(f2).scalar(a0).scalar(a1).scalar(a2).run(),
              f1 + f2 + std::hypot(f1, f2) + disp, 1e-15);
  EXPECT_NEAR(Call("hfblendint").scalar(f1).scalar(f2).scalar(a0).scalar(a1).scalar(a2).run(),
              f1 + f2 - std::hypot(f1, f2) + disp, 1e-15);
}

TEST(Blends, AtTheirLimitsStayFinite) {
  // Both arguments 0: the full displacement a0; huge arguments: no overflow, the displacement
  // vanishes; a zero a1 is a model error (the original's R_ check) with the plain R-function.
  EXPECT_DOUBLE_EQ(Call("hfblenduni").scalar(0).scalar(0).scalar(0.5).scalar(1).scalar(1).run(), 0.5);
  const double huge = Call("hfblenduni").scalar(1e300).scalar(1e300).scalar(0.5).scalar(1e-3).scalar(1e-3).run();
  EXPECT_TRUE(std::isfinite(huge));
  EXPECT_GT(huge, 2e300);
  const double tiny = Call("hfblendint").scalar(1e-300).scalar(-1e-300).scalar(1e-3).scalar(1).scalar(1).run();
  EXPECT_DOUBLE_EQ(tiny, 1e-3);
  Call bad("hfblenduni");
  bad.scalar(1).scalar(2).scalar(0.5).scalar(0).scalar(1);
  EXPECT_DOUBLE_EQ(bad.run(), 3 + std::sqrt(5.0));
  EXPECT_TRUE(bad.raised());
}

TEST(Bezier, ConstantControlValuesGiveTheConstantInsideTheBox) {
  // With all control values c > 0 the Bezier function is c (the Bernstein basis sums to 1);
  // the result is the R-intersection with the box.
  const std::vector<double> box = {0, 0, 0, 2, 2, 2}, w(3 * 4 * 2, 0.7);
  const std::vector<double> x = {0.5, 1.2, 1.9};
  const double f = Call("hfbeziervolume").array(x).scalar(3).scalar(4).scalar(2).array(box).array(w).run();
  const double sx = (2 - 0.5) * 0.5, sy = (2 - 1.2) * 1.2, sz = (2 - 1.9) * 1.9;
  auto rint = [](double a, double b) { return a + b - std::sqrt(a * a + b * b); };
  EXPECT_NEAR(f, rint(rint(rint(sx, sy), sz), 0.7), 1e-14);
  EXPECT_LT(Call("hfbeziervolume").array({3, 1, 1}).scalar(3).scalar(4).scalar(2).array(box).array(w).run(), 0.0);
}

TEST(Bezier, IndexesItsControlValuesAlongXThenZThenY) {
  // l = m = n = 2: w[i*4 + j*2 + k] weighs (1-u or u)(1-w or w)(1-v or v), w along z, v along y.
  std::vector<double> w(8, 0.0);
  w[0 * 4 + 1 * 2 + 0] = 1.0;  // i = 0 (x low), j = 1 (z high), k = 0 (y low)
  const std::vector<double> box = {0, 0, 0, 1, 1, 1};
  const double u = 0.2, v = 0.3, t = 0.9;
  const double value = (1 - u) * t * (1 - v);
  const double f = Call("hfbeziervolume").array({u, v, t}).scalar(2).scalar(2).scalar(2).array(box).array(w).run();
  auto rint = [](double a, double b) { return a + b - std::sqrt(a * a + b * b); };
  const double cube = rint(rint((1 - u) * u, (1 - v) * v), (1 - t) * t);
  EXPECT_NEAR(f, rint(cube, value), 1e-15);
}

}  // namespace
}  // namespace hfvox::lib::testing
