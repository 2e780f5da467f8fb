// Where the camera rays of a pixel's neighbours pass a point of the pixel's own ray: how far
// one pixel is at that depth, so that a media can tell how its density changes from one pixel
// to the next (npr_threshold's `edges smooth`, see level_blend.h).
#ifndef NPR_PIXEL_FOOTPRINT_H
#define NPR_PIXEL_FOOTPRINT_H

#include <array>
#include <optional>

#include "npr/vec3.h"

namespace npr {

// The camera ray of one sample and those one pixel to its right (x + 1) and below (y + 1).
struct PixelFootprint {
  Ray centre, right, below;
};

// From a point to the nearest points of the right and lower neighbours' rays.
struct PixelOffsets {
  Vec3 right, below;
};

// The offsets at point p of `ray`, when `ray` runs along the footprint's camera ray (the
// camera ray itself or its continuation through a surface that does not bend it); nullopt
// for any other ray (reflected, refracted: which pixel it belongs to is not known here) and
// for degenerate footprints.
std::optional<PixelOffsets> offsetsAt(const PixelFootprint& footprint, const Ray& ray, const Vec3& p);

// offsetsAt of the points at t0 and t1 of `ray`, with one check of the ray.
std::optional<std::array<PixelOffsets, 2>> offsetsAtEnds(const PixelFootprint& footprint, const Ray& ray, double t0,
                                                          double t1);

}  // namespace npr

#endif
