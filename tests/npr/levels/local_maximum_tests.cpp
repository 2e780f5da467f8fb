// Specification of local_maximum.h: the estimate of a peak near a known point of a ray.
#include "npr/local_maximum.h"

#include <gtest/gtest.h>

#include <cmath>

namespace npr {
namespace {

struct Peak : DensityFunction {
  double at = 0.37;
  double operator()(const Vec3& p) const override { return 0.8 * std::exp(-(p.z - at) * (p.z - at) / 0.01); }
};
const Ray kAlongZ{{0, 0, 0}, {0, 0, 1}};

TEST(LocalMaximum, APeakWithinReachIsFoundToAFractionOfItsHeight) {
  Peak f;
  const LocalMaximum m = maximumNear(f, kAlongZ, 0.3, f(kAlongZ.at(0.3)), 0.15, 0.0, 1.0);
  EXPECT_NEAR(m.depth, 0.37, 0.01);
  EXPECT_NEAR(m.density, 0.8, 0.002);
  EXPECT_EQ(m.density, f(kAlongZ.at(m.depth))) << "the density returned is the density there";
}

TEST(LocalMaximum, ThePointGivenIsKeptWhenNothingNearIsHigher) {
  Peak f;
  const double d0 = f(kAlongZ.at(0.37));
  const LocalMaximum m = maximumNear(f, kAlongZ, 0.37, d0, 0.2, 0.0, 1.0);
  EXPECT_GE(m.density, d0);
  EXPECT_NEAR(m.depth, 0.37, 1e-3);
}

TEST(LocalMaximum, SamplesStayInsideTheSegment) {
  struct Rising : DensityFunction {
    double operator()(const Vec3& p) const override { return p.z <= 1.0 ? p.z : 99.0; }
  } f;
  const LocalMaximum m = maximumNear(f, kAlongZ, 0.95, 0.95, 0.2, 0.0, 1.0);
  EXPECT_EQ(m.depth, 1.0);
  EXPECT_EQ(m.density, 1.0);
}

}  // namespace
}  // namespace npr
