// The sample of the level surface a pixel shows (see visible_surface.h).
#include "npr/visible_surface.h"

#include <cmath>

#include "npr/lit_tones.h"
#include "npr/world_width.h"

namespace npr {

std::optional<SurfaceSample> visibleSurface(const MediaStyle& style, const MediaDensity& density, const Ray& ray,
                                            double depth, const CrossingResult& found, int tone,
                                            const PixelFootprint* footprint, const DensityFunction& pointwise) {
  const int level = style.threshold ? style.thresholdLevel(found.level) : 0;
  if (level < 1) return std::nullopt;
  const double t = found.firstCrossing[mergedLevelOf(style, level) - 1];
  const Vec3 p = ray.at(t);
  const double segment = depth * std::sqrt(ray.direction.x * ray.direction.x + ray.direction.y * ray.direction.y +
                                           ray.direction.z * ray.direction.z);
  double step = 1e-4 * segment;
  if (footprint != nullptr)
    if (const std::optional<double> size = pixelSizeAt(*footprint, ray, p); size && *size > 0) step = 0.5 * *size;
  if (!(step > 0) || !std::isfinite(step)) step = 1e-6;
  // Without suggestive contours only the normal is needed: the gradient alone (the lit cartoon's);
  // hatching fixed to the screen alone needs not even that (the sample then has no normal).
  const bool curvature = style.needsCurvature();
  DensityJet jet;
  if (curvature)
    jet = density.jet(p, step, pointwise);
  else if (style.needsNormals())
    jet.gradient = density.gradient(p, step, pointwise);
  SurfaceSample s = sampleSurface(ray, t, level, jet, curvature, footprint);
  s.tone = std::uint8_t(tone);
  return s;
}

}  // namespace npr
