// What a cartoon media's pixel leaves for pen and ink (npr/ink_lines.h, npr/hatching.h) while its
// centre ray is traced: the sample of the level surface it shows (npr/surface_sample.h), taken at
// the ray's first crossing of the deepest npr_threshold level it reaches, with the density's jet
// there (MediaDensity::jet; its gradient alone, MediaDensity::gradient, for styles without
// suggestive contours, which need no curvature; nothing of it for hatching fixed to the screen
// alone, which needs no normal: MediaStyle::needsNormals).
//
// Densities differentiated numerically take differences over half a pixel (the pixel's size at
// the crossing, world_width.h): detail finer than a pixel cannot be drawn, and differences that
// small smooth away the sampling noise of a function evaluated in floating point. Without a
// footprint (a ray that is not the camera ray continued) the step is 1e-4 of the ray's segment,
// as the lit cartoon's normals take it.
#ifndef NPR_VISIBLE_SURFACE_H
#define NPR_VISIBLE_SURFACE_H

#include <optional>

#include "npr/density_function.h"
#include "npr/media_density.h"
#include "npr/media_style.h"
#include "npr/pixel_footprint.h"
#include "npr/surface_sample.h"
#include "npr/threshold_crossings.h"

namespace npr {

// The sample for `style` (which needsSurfaces()) of the ray whose segment [0, depth] found
// `found`; `tone` is the lit tone the pixel shows (1..tones, 0 when unlit). nullopt where the ray
// reaches no npr_threshold level.
std::optional<SurfaceSample> visibleSurface(const MediaStyle& style, const MediaDensity& density, const Ray& ray,
                                            double depth, const CrossingResult& found, int tone,
                                            const PixelFootprint* footprint, const DensityFunction& pointwise);

}  // namespace npr

#endif
