// What the pen-and-ink pass (npr/ink_lines.h, npr/hatching.h) knows of the level surface a pixel
// shows: taken where the pixel's centre ray first crosses the level it shows, with the exact
// normal of the density there, while the frame is traced; used once it is traced.
//
// Besides the point, the normal and the view, a sample keeps how the surface moves from this
// pixel to the next: where the tangent plane meets the neighbouring pixels' camera rays
// (pixel_footprint.h). For the neighbour's ray o + s d' and the plane through p with normal n
// that is at s = (p - o) . n / (d' . n), so
//     step = o + d' (p - o) . n / (d' . n) - p.
// Its component along the view is the depth change a smooth surface would have to the neighbour
// (the silhouette test), its product with a plane's normal the rate at which world-anchored
// hatching planes pass by (the hatching's spacing on screen).
#ifndef NPR_SURFACE_SAMPLE_H
#define NPR_SURFACE_SAMPLE_H

#include <cstdint>
#include <limits>

#include "npr/density_jet.h"
#include "npr/pixel_footprint.h"
#include "npr/vec3.h"

namespace npr {

// A point or vector in single precision (a frame keeps one sample per pixel).
struct Float3 {
  float x = 0, y = 0, z = 0;
  Float3() = default;
  explicit Float3(const Vec3& v) : x(float(v.x)), y(float(v.y)), z(float(v.z)) {}
  Vec3 vec() const { return Vec3{x, y, z}; }
};

struct SurfaceSample {
  static constexpr float kUnknown = std::numeric_limits<float>::quiet_NaN();
  // The npr_threshold level whose surface this is (1-based); 0: none, and then the other fields
  // mean nothing (a frame's record leaves them all-zero: npr/zeroed_array.h).
  std::uint8_t level = 0;
  std::uint8_t tone = 0;   // the lit tone shown there (1..tones); 0: not lit
  Float3 point;            // where the centre ray first crosses the level (world)
  Float3 normal;           // unit outward normal -grad d / |grad d|; zero on a plateau
  Float3 toCamera;         // unit view vector: minus the ray's direction
  float facing = kUnknown;  // n . v: >= 0 where the ray enters the level inside its container
  // The tangent plane's points on the right and lower neighbours' rays, minus `point` (world);
  // NaN without a footprint (a ray that is not the camera ray continued) or where the
  // neighbour's ray grazes the plane (|d' . n| < 1e-6 |d'|: the step has no useful bound).
  Float3 stepRight, stepDown;
  float worldPerPixel = kUnknown;    // the pixel's size at the point (world_width.h)
  float cameraDistance = kUnknown;   // from the camera (its rays' origin) to the point
  float radialCurvature = kUnknown;  // kappa_r (1 / world units), when asked for and defined
  Float3 radial;                     // w = v - (v . n) n, with the curvature

  bool hasSteps() const { return stepRight.x == stepRight.x && stepDown.x == stepDown.x; }
};

// The sample at depth t of `ray` (world space) for the level `level`, from the density's jet
// there (`jet.hessian` used only with `curvature`). `footprint` is the pixel's camera rays, or
// null when they are not known (focal blur): then steps and sizes stay unknown.
SurfaceSample sampleSurface(const Ray& ray, double t, int level, const DensityJet& jet, bool curvature,
                            const PixelFootprint* footprint);

}  // namespace npr

#endif
