// The lines an inker draws inside a level's region (npr_threshold's `lines { }`), found after
// tracing from each pixel's sample of its visible level surface (npr/surface_sample.h).
//
// Every line runs between pixel centres, through the edges joining two neighbouring pixels that
// show the same level (the level's outline, where the level changes, is `outline`'s):
//
// Silhouettes (occluding contours inside the region) cross an edge where
//   - the first visible crossing jumps in depth because the nearer surface turned away
//     (N . V = 0) between the two pixels. A smooth surface changes depth from a pixel to the next
//     by about what its tangent plane predicts (SurfaceSample::step . V). Approaching its own
//     contour a continuous surface recedes ever faster, so the farther pixel's prediction is the
//     larger one; behind an occluding contour the farther pixel shows another part of the
//     surface, whose prediction knows nothing of the jump. So an edge is a silhouette where the
//     depth difference exceeds kJumpRatio times the farther pixel's predicted change plus
//     kJumpMargin pixel sizes, and the nearer surface's tangent plane does not come towards the
//     camera on the way to the farther pixel (it turned away from it); the line crosses the
//     edge at its midpoint, on the boundary between the two pixels;
//   - or N . V changes sign (at a first crossing inside its container N . V >= 0, so this is
//     where the level already fills the container where the ray enters it), where the linear
//     interpolation of N . V along the edge is 0.
//
// Suggestive contours (DeCarlo et al. 2003, Definition I; found in volumes by Burns et al. 2005)
// cross an edge between two pixels of one smooth surface where the radial curvature kappa_r
// changes sign, at the zero of its linear interpolation, if there its derivative along
// w = v - (v . n) n (not normalised, |w| = sin theta, as DeCarlo et al.'s w, so the derivative
// fades where the surface is seen head-on) is positive: D_w kappa_r times the squared distance
// from the camera (which makes it independent of the scene's scale and of the zoom) must exceed
// the `suggestive_threshold`. D_w kappa_r at a pixel is the screen gradient of kappa_r (central
// differences over the pixel's neighbours on the same surface, one-sided at its border) along
// w written in the pixel's tangent steps: w = a stepRight + b stepDown (least squares), so
// D_w kappa_r = a dk/dx + b dk/dy. kappa_r is first averaged over each pixel and its neighbours
// on the same surface ([1 2 1] / 4 across, then down): a tricubic interpolant is only C1, its
// second derivatives jump at every cell face, and unsmoothed those jumps cut the contours into
// specks.
//
// Marked edges are joined cell by cell of the grid of pixel centres: a cell with two marked
// edges gets a segment between their points, one with three or four a segment from each point
// to their centroid; pieces shorter than kMinLineLength in all are dropped. Widths: the nearer pixel's size decides a silhouette's world width, the
// mean of both a suggestive contour's. Deterministic: with `threads`, bands of rows are marked,
// joined and drawn each by one thread from read-only samples (npr/row_bands.h), and the lines
// and pixels are those of one thread, at any thread count.
#ifndef NPR_INK_LINES_H
#define NPR_INK_LINES_H

#include <vector>

#include "npr/ink_style.h"
#include "npr/stroke.h"
#include "npr/stroke_images.h"
#include "npr/surface_sample.h"

namespace npr {

constexpr double kJumpRatio = 1.5;
constexpr double kJumpMargin = 2.0;
// Pieces of line shorter than this (pixels, all their segments joined end to end) are dropped:
// specks of a pixel or two are noise of the sampling, not lines.
constexpr double kMinLineLength = 3.0;

// One sample per pixel, row-major, top row first (level 0: no surface).
struct SurfaceImageView {
  const SurfaceSample* samples = nullptr;
  int width = 0;
  int height = 0;
  const SurfaceSample& at(int x, int y) const { return samples[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

// The neighbour of a pixel an edge leads to.
enum class EdgeAxis { Right, Down };

// The tests of one edge from `a` to its neighbour `b` (to the right of or below a), as above.
bool depthJumpBetween(const SurfaceSample& a, const SurfaceSample& b, EdgeAxis axis);
bool facingFlipsBetween(const SurfaceSample& a, const SurfaceSample& b);

enum class InkLineKind { Silhouette, Suggestive };

struct InkSegment {
  StrokePoint from, to;  // image coordinates (stroke.h)
  double width = 1.0;    // pixels
  InkLineKind kind = InkLineKind::Silhouette;
};

// kappa_r of every pixel averaged with its neighbours on the same surface, row-major.
std::vector<double> smoothedRadialCurvature(const SurfaceImageView& surfaces, int threads = 1);
// D_w kappa_r at every pixel from the given kappa_r of every pixel (NaN where it cannot be
// estimated), row-major.
std::vector<double> radialCurvatureDerivatives(const SurfaceImageView& surfaces, const std::vector<double>& curvature,
                                               int threads = 1);

// The segments of one lines block. Throws std::invalid_argument for a bad style (lineStyleError)
// or a view without samples.
std::vector<InkSegment> findInkLines(const SurfaceImageView& surfaces, const LineStyle& style, int threads = 1);

// Draws segments, anti-aliased (the stroke pass's coverage, stroke_raster.h), in one colour over
// the image.
void drawInkSegments(const std::vector<InkSegment>& segments, const StrokeColour& colour, const RgbaImageView& image);
// The same coverage blended into each of the images (all of one size), rows split among
// `threads`. Throws std::invalid_argument for images of different sizes.
void drawInkSegments(const std::vector<InkSegment>& segments, const StrokeColour& colour,
                     const std::vector<RgbaImageView>& images, int threads);

}  // namespace npr

#endif
