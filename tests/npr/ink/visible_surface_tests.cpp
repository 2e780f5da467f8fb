// Specification of what a media's pixel leaves for pen and ink while it is traced
// (npr/visible_surface.h).
#include "npr/visible_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <vector>

#include "ink_scene.h"
#include "npr/world_width.h"

namespace npr {
namespace {

using test::PinholeCamera;

// Levels 0.3 and 0.6 of one ball of radius 2 (level T is the sphere of radius 2 (1 - T)), with
// suggestive contours asked for.
MediaStyle levels03And06() {
  MediaStyle m;
  m.threshold = ThresholdStyle{};
  for (double t : {0.3, 0.6}) {
    ThresholdEntry e;
    e.threshold = t;
    m.threshold->entries.push_back(e);
  }
  return m;
}

MediaStyle twoLevels() {
  MediaStyle m = levels03And06();
  LineStyle l;
  l.suggestive = true;
  m.threshold->lines.push_back(l);
  EXPECT_EQ(m.finalize(), "");
  return m;
}

struct Traced {
  PinholeCamera camera{{0, 0, -10}, {0, 0, 0}, 30.0, 64, 64};
  test::Balls ball{{{{0, 0, 0}, 2.0}}};
  MediaStyle style = twoLevels();
  MediaDensity density = MediaDensity::sampled();

  std::optional<SurfaceSample> at(int x, int y, int tone, const DensityFunction* pointwise = nullptr) const {
    const PixelFootprint footprint = camera.footprint(x, y);
    const DensityFunction& f = pointwise ? *pointwise : ball;
    CrossingOptions options;
    options.samples = 64;
    const CrossingResult found = density.find(footprint.centre, 0, 20, style.thresholds.data(), 2, options, f);
    return visibleSurface(style, density, footprint.centre, 20, found, tone, &footprint, f);
  }
};

TEST(VisibleSurface, APixelShowsTheFirstCrossingOfTheDeepestLevelItReaches) {
  const Traced traced;
  const std::optional<SurfaceSample> s = traced.at(36, 29, 3);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->level, 2);
  EXPECT_EQ(s->tone, 3);
  EXPECT_NEAR(test::norm(s->point.vec()), 0.8, 1e-4) << "on the sphere of level 0.6";
  const Vec3 out = test::unit(s->point.vec());
  EXPECT_NEAR(test::dot(s->normal.vec(), out), 1.0, 1e-4) << "the sphere's outward normal";
  EXPECT_TRUE(s->hasSteps());
  EXPECT_TRUE(std::isfinite(s->radialCurvature)) << "suggestive contours ask for it";
  EXPECT_NEAR(s->radialCurvature, 1.25, 0.01) << "a sphere curves by 1 / radius in every direction";
}

TEST(VisibleSurface, ARayThatReachesNoLevelLeavesNoSample) {
  const Traced traced;
  EXPECT_FALSE(traced.at(2, 2, 0));
}

// A function that remembers how far from the sample point it is evaluated along x.
struct Probe : DensityFunction {
  const DensityFunction* inner;
  mutable std::mutex m;
  mutable std::vector<double> xs;
  double operator()(const Vec3& p) const override {
    std::lock_guard<std::mutex> lock(m);
    xs.push_back(p.x);
    return (*inner)(p);
  }
};

TEST(VisibleSurface, ADensityDifferentiatedNumericallyIsDifferencedOverHalfAPixel) {
  const Traced traced;
  Probe probe;
  probe.inner = &traced.ball;
  const std::optional<SurfaceSample> s = traced.at(36, 29, 0, &probe);
  ASSERT_TRUE(s);
  const double pixel = s->worldPerPixel;
  ASSERT_GT(pixel, 0.0);
  // the jet's 19 evaluations are the last; its x offsets are 0 and +-h
  const std::vector<double> last(probe.xs.end() - 19, probe.xs.end());
  double h = 0;
  for (double x : last) h = std::max(h, std::fabs(x - s->point.x));
  EXPECT_NEAR(h, 0.5 * pixel, 1e-4 * pixel);
}

// Lit tones with hatching (fixed to the screen, or on world planes with `world`), no lines.
MediaStyle hatchedOnly(bool world) {
  MediaStyle m = levels03And06();
  m.threshold->lit = LitStyle{};
  m.threshold->lit->tones = 3;
  m.threshold->lit->hatch = HatchStyle{};
  m.threshold->lit->hatch->worldAnchored = world;
  if (world) m.threshold->lit->hatch->spacing = 0.2;
  EXPECT_EQ(m.finalize(), "");
  return m;
}

TEST(VisibleSurface, HatchingFixedToTheScreenAloneEvaluatesNoGradientAndOnWorldPlanesDoes) {
  for (bool world : {false, true}) {
    Traced traced;
    traced.style = hatchedOnly(world);
    const PixelFootprint footprint = traced.camera.footprint(36, 29);
    CrossingOptions options;
    options.samples = 64;
    const CrossingResult found =
        traced.density.find(footprint.centre, 0, 20, traced.style.thresholds.data(), 2, options, traced.ball);
    Probe probe;
    probe.inner = &traced.ball;
    const std::optional<SurfaceSample> s =
        visibleSurface(traced.style, traced.density, footprint.centre, 20, found, 2, &footprint, probe);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->level, 2);
    EXPECT_EQ(s->tone, 2);
    EXPECT_GT(s->worldPerPixel, 0.0f) << "world widths still know the pixel's size";
    EXPECT_EQ(traced.style.needsNormals(), world);
    if (world) {
      EXPECT_FALSE(probe.xs.empty()) << "world planes need the tangent steps, so the normal";
      EXPECT_TRUE(s->hasSteps());
    } else {
      EXPECT_TRUE(probe.xs.empty()) << "the density was evaluated " << probe.xs.size() << " times";
    }
  }
}

}  // namespace
}  // namespace npr
