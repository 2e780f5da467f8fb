// Hatching of the lit cartoon's tones (lit { hatch { } }, npr/ink_style.h), drawn after tracing
// from each pixel's sample of its visible level surface (npr/surface_sample.h).
//
// Of a lit block's n tones the brightest (n) is not hatched; every tone below it is, with one
// family of parallel lines, and the darkest (tone 1: the shadow side and cast shadows) with a
// second family at right angles when `cross on`. A family is the set of lines {h = k}, k whole,
// of a phase h over the image:
//   screen: h = (q . m) / S for the pixel centre q (image coordinates, y down) and the unit m
//           = (sin a, cos a) across lines at angle a counter-clockwise from the image's x axis,
//           so the lines are S pixels apart everywhere;
//   world:  h = (p . m) / S for the visible point p and the world unit m = (-sin a, cos a, 0):
//           the lines are the visible surface's intersections with the parallel world planes
//           p . m = k S, S world units apart, at angle a in the image of a camera looking along
//           +z with y up (POV-Ray's default); they stay on the smoke when the camera turns.
// A pixel's distance to the nearest line is |h - round(h)| / |grad h|, with grad h its change
// per pixel (1/S on screen; m . step / S in the world, from the sample's tangent steps), and its
// coverage is the stroke pass's anti-aliased falloff for a line of the block's width at that
// distance (stroke_raster.h). Where world lines crowd closer than four widths (towards a
// silhouette, where the planes meet the surface at a glancing angle) they fade out, reaching 0 at
// two widths apart, instead of filling the pixel grey. Deterministic, per pixel, at any thread
// count.
#ifndef NPR_HATCHING_H
#define NPR_HATCHING_H

#include <vector>

#include "npr/ink_lines.h"
#include "npr/ink_style.h"
#include "npr/stroke_images.h"
#include "npr/surface_sample.h"

namespace npr {

// The hatching's coverage (0..1) of pixel (x, y) whose sample is `s`, for a lit block of `tones`
// tones: 0 where the pixel shows no level, is not lit (tone 0) or shows the brightest tone.
double hatchCoverage(const HatchStyle& style, int tones, const SurfaceSample& s, int x, int y);

// Draws the hatching of every pixel over the image in the style's colour; the view and the image
// are the frame's rows from `top` on (screen hatching is anchored to the frame). Throws
// std::invalid_argument for a bad style (hatchStyleError) or sizes that differ.
void drawHatching(const HatchStyle& style, int tones, const SurfaceImageView& surfaces, const RgbaImageView& image,
                  int top = 0);
// The same hatching blended into each of the images (all the surfaces' size), rows split among
// `threads`: each pixel is computed by one thread from its own sample, so the picture is the
// same at any thread count.
void drawHatching(const HatchStyle& style, int tones, const SurfaceImageView& surfaces,
                  const std::vector<RgbaImageView>& images, int top, int threads);

}  // namespace npr

#endif
