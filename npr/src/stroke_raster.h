#pragma once
// Anti-aliased drawing of strokes: coverage of a thick curve per pixel, composited once per
// level so that overlapping strokes of one level (at their joints) are not blended twice.

#include <vector>

#include "npr/stroke.h"
#include "npr/stroke_images.h"
#include "npr/stroke_style.h"

namespace npr::detail {

// Coverage of a pixel whose centre is at distance d from a curve drawn `width` wide:
// 1 inside, falling linearly to 0 over one pixel across the edge (width >= 1); a thinner
// stroke is a one-pixel falloff scaled by its width. Across the curve it integrates to width.
double strokeCoverage(double distance, double width);

class LevelCoverage {
 public:
  LevelCoverage(int width, int height);

  // Flattens the stroke's Bezier into short segments and raises each pixel near them to the
  // stroke's coverage there (max over everything added since the last composite).
  void add(const Stroke& stroke);

  // Blends the colour over the image by the accumulated coverage, then clears it.
  void compositeInto(const RgbaImageView& image, const StrokeColour& colour);

 private:
  void addSegment(double ax, double ay, double bx, double by, double width);

  int width_;
  int height_;
  std::vector<float> coverage_;
  std::vector<std::size_t> touched_;  // pixels with non-zero coverage, each once
};

}  // namespace npr::detail
