// Space transformations: each maps xt in place by the inverse transformation and returns 1;
// checked against hand-computed coordinates.
#include <gtest/gtest.h>

#include <cmath>

#include "call.h"

namespace hfvox::lib::testing {
namespace {

std::vector<double> mapped(const char* name, std::vector<double> xt, std::vector<double> scalars,
                           double* result = nullptr) {
  Call c(name);
  c.array(std::move(xt));
  for (double s : scalars) c.scalar(s);
  const double r = c.run();
  if (result) *result = r;
  return c.arg(0);
}

void expect_point(const std::vector<double>& got, std::vector<double> want, double tol = 1e-15) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << "coordinate " << i;
}

TEST(Shift3D, SubtractsTheShiftAndReturnsOne) {
  double r = 0;
  expect_point(mapped("hfshift3d", {1, 2, 3}, {0.5, -1, 2}, &r), {0.5, 3, 1});
  EXPECT_EQ(r, 1.0);
}

TEST(Scale3D, DividesByTheScaleAndRejectsZero) {
  expect_point(mapped("hfscale3d", {1, 2, 3}, {2, -4, 0.5}), {0.5, -0.5, 6});
  Call c("hfscale3d");
  c.array({1, 2, 3}).scalar(1).scalar(0).scalar(1);
  c.run();
  EXPECT_TRUE(c.raised());
  expect_point(c.arg(0), {1, 2, 3});
}

TEST(Rotate3D, TurnsThePointByMinusTheta) {
  const double q = M_PI / 2;
  expect_point(mapped("hfrotate3dz", {1, 0, 5}, {q}), {0, -1, 5});
  expect_point(mapped("hfrotate3dx", {5, 1, 0}, {q}), {5, 0, -1});
  expect_point(mapped("hfrotate3dy", {0, 5, 1}, {q}), {-1, 5, 0});
  // An object rotated by theta, evaluated at the rotated point, is the original object.
  const auto p = mapped("hfrotate3dz", {std::cos(0.3), std::sin(0.3), 0}, {0.3});
  expect_point(p, {1, 0, 0});
}

TEST(Twist, RotatesByTheAngleInterpolatedAlongTheAxis) {
  // theta goes from 0 at z = 0 to pi at z = 2: at z = 1 it is pi/2.
  expect_point(mapped("hftwistz", {1, 0, 1}, {0, 2, 0, M_PI}), {0, -1, 1});
  expect_point(mapped("hftwistz", {1, 0, 0}, {0, 2, 0, M_PI}), {1, 0, 0});
  expect_point(mapped("hftwistx", {1, 1, 0}, {0, 2, 0, M_PI}), {1, 0, -1});
  expect_point(mapped("hftwisty", {0, 1, 1}, {0, 2, 0, M_PI}), {-1, 1, 0});
}

TEST(Stretch3D, ScalesAboutTheReferencePoint) {
  Call c("hfstretch3d");
  c.array({3, 1, -1}).array({1, 1, 1}).scalar(2).scalar(4).scalar(0.5);
  c.run();
  expect_point(c.arg(0), {2, 1, -3});
}

TEST(Taper, ScalesTheOtherCoordinatesByTheInterpolatedFactor) {
  // scale 1 at z = 0 to 3 at z = 2: at z = 1 the scale is 2.
  expect_point(mapped("hftaperz", {2, 4, 1}, {0, 2, 1, 3}), {1, 2, 1});
  expect_point(mapped("hftaperz", {2, 4, -5}, {0, 2, 1, 3}), {2, 4, -5});
  expect_point(mapped("hftaperz", {3, 6, 7}, {0, 2, 1, 3}), {1, 2, 7});
  expect_point(mapped("hftaperx", {1, 2, 4}, {0, 2, 1, 3}), {1, 1, 2});
  expect_point(mapped("hftapery", {2, 1, 4}, {0, 2, 1, 3}), {1, 1, 2});
  // A scale below EPS is taken as 1, as in the original.
  expect_point(mapped("hftaperz", {2, 4, 1}, {0, 2, 0, 0}), {2, 4, 1});
}

TEST(SpaceMap, MovesPointsNearTheTargetBackTowardsTheSource) {
  // At the target itself the potential is 1, so the point maps to target - (target - source).
  Call exp_map("hfspacemapexp");
  exp_map.array({1, 1, 0}).array({0, 0, 0}).array({1, 1, 0}).array({1, 1, 1});
  exp_map.run();
  expect_point(exp_map.arg(0), {0, 0, 0});
  Call cubic("hfspacemapcubic");
  cubic.array({1, 1, 0}).array({0, 0, 0}).array({1, 1, 0}).array({1, 1, 1});
  cubic.run();
  expect_point(cubic.arg(0), {0, 0, 0});
  // Beyond the cubic potential's support nothing moves.
  Call far("hfspacemapcubic");
  far.array({9, 9, 9}).array({0, 0, 0}).array({1, 1, 0}).array({1, 1, 1});
  far.run();
  expect_point(far.arg(0), {9, 9, 9});
  // The exponential potential at distance 1 unit: exp(-1).
  Call e1("hfspacemapexp");
  e1.array({1, 1, 2}).array({0, 0, 0}).array({1, 1, 0}).array({1, 1, 2});
  e1.run();
  expect_point(e1.arg(0), {1 - std::exp(-1.0), 1 - std::exp(-1.0), 2}, 1e-15);
}

TEST(Transformations, HugeOrDegenerateParametersNeverProduceNonFiniteCoordinates) {
  for (const auto& p : {mapped("hfscale3d", {1e300, 1, 1}, {1e-5, 1, 1}), mapped("hftwistz", {1, 1, 1}, {1, 1, 0, 1}),
                        mapped("hftaperz", {1e300, 1, 0.5}, {0, 1, 1e-5, 1e-5})}) {
    for (double v : p) EXPECT_TRUE(std::isfinite(v));
  }
}

}  // namespace
}  // namespace hfvox::lib::testing
