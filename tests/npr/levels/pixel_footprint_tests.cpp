// Specification of pixel_footprint.h: how far the neighbouring pixels' camera rays are at a
// point of a pixel's ray.
#include "npr/pixel_footprint.h"

#include <gtest/gtest.h>

#include <cmath>

namespace npr {
namespace {

Vec3 unit(Vec3 v) {
  const double l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return {v.x / l, v.y / l, v.z / l};
}

// A pinhole at the origin looking along +z, pixels of 0.01 (of the focal length) at depth 1.
PixelFootprint pinhole(double x, double y) {
  PixelFootprint f;
  f.centre = Ray{{0, 0, 0}, unit({x, y, 1})};
  f.right = Ray{{0, 0, 0}, unit({x + 0.01, y, 1})};
  f.below = Ray{{0, 0, 0}, unit({x, y - 0.01, 1})};
  return f;
}

TEST(PixelFootprint, AnOrthographicPixelIsTheSameSizeAtEveryDepth) {
  PixelFootprint f;
  f.centre = Ray{{0, 0, -5}, {0, 0, 1}};
  f.right = Ray{{0.02, 0, -5}, {0, 0, 1}};
  f.below = Ray{{0, -0.02, -5}, {0, 0, 1}};
  for (double z : {-4.0, 0.0, 3.0}) {
    const auto o = offsetsAt(f, f.centre, {0, 0, z});
    ASSERT_TRUE(o);
    EXPECT_NEAR(o->right.x, 0.02, 1e-15);
    EXPECT_NEAR(o->right.y, 0.0, 1e-15);
    EXPECT_NEAR(o->below.y, -0.02, 1e-15);
  }
}

TEST(PixelFootprint, APerspectivePixelGrowsWithTheDistanceFromThePinhole) {
  const PixelFootprint f = pinhole(0, 0);
  const auto near = offsetsAt(f, f.centre, {0, 0, 1}), far = offsetsAt(f, f.centre, {0, 0, 10});
  ASSERT_TRUE(near && far);
  EXPECT_NEAR(near->right.x, 0.01, 1e-5);
  EXPECT_NEAR(far->right.x, 0.1, 1e-4);
  EXPECT_NEAR(far->below.y, -0.1, 1e-4);
}

TEST(PixelFootprint, TheCameraRayContinuedThroughASurfaceKeepsItsFootprint) {
  const PixelFootprint f = pinhole(0.2, 0.1);
  const Ray inside{f.centre.at(3.0), f.centre.direction};  // a new ray from where it entered a box
  const auto o = offsetsAt(f, inside, inside.at(2.0)), direct = offsetsAt(f, f.centre, f.centre.at(5.0));
  ASSERT_TRUE(o && direct);
  EXPECT_NEAR(o->right.x, direct->right.x, 1e-12);
  EXPECT_NEAR(o->below.y, direct->below.y, 1e-12);
}

TEST(PixelFootprint, TheOffsetsAtTheEndsOfASegmentAreThoseAtItsTwoPoints) {
  const PixelFootprint f = pinhole(0.2, 0.1);
  const Ray continued{f.centre.at(2.0), f.centre.direction};
  const auto ends = offsetsAtEnds(f, continued, 0.5, 4.0);
  ASSERT_TRUE(ends);
  for (int e = 0; e < 2; ++e) {
    const auto o = offsetsAt(f, continued, continued.at(e == 0 ? 0.5 : 4.0));
    ASSERT_TRUE(o);
    EXPECT_EQ((*ends)[e].right.x, o->right.x);
    EXPECT_EQ((*ends)[e].right.y, o->right.y);
    EXPECT_EQ((*ends)[e].below.y, o->below.y);
  }
  const Ray bent{f.centre.at(3.0), unit({0.1, 0, 1})};
  EXPECT_FALSE(offsetsAtEnds(f, bent, 0.0, 1.0));
}

TEST(PixelFootprint, AReflectedOrRefractedRayHasNoFootprint) {
  const PixelFootprint f = pinhole(0, 0);
  const Ray bent{f.centre.at(3.0), unit({0.1, 0, 1})};
  EXPECT_FALSE(offsetsAt(f, bent, bent.at(1.0)));
  const Ray shifted{{0.001, 0, 3}, f.centre.direction};
  EXPECT_FALSE(offsetsAt(f, shifted, shifted.at(1.0)));
}

}  // namespace
}  // namespace npr
