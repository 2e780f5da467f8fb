#pragma once
// Anti-aliased drawing of strokes: coverage of a thick curve per pixel, composited once per
// level so that overlapping strokes of one level (at their joints) are not blended twice.

#include <cstdint>
#include <vector>

#include "npr/stroke.h"
#include "npr/stroke_images.h"
#include "npr/stroke_style.h"
#include "stroke_path.h"

namespace npr::detail {

// Coverage of a pixel whose centre is at distance d from a curve drawn `width` wide:
// 1 inside, falling linearly to 0 over one pixel across the edge (width >= 1); a thinner
// stroke is a one-pixel falloff scaled by its width. Across the curve it integrates to width.
double strokeCoverage(double distance, double width);

// Blends `colour` over one premultiplied-alpha RGBA pixel by coverage c (POV-Ray's rule for
// filter and transmit, below).
void blendPixel(float* rgba, float c, const StrokeColour& colour);

class LevelCoverage {
 public:
  // The coverage of the rows [firstRow, firstRow + rows) of a width x height frame (all of them
  // by default): what is added is drawn in those rows only, exactly as it is drawn there in
  // the whole frame, so that threads can each draw one band (npr/row_bands.h).
  LevelCoverage(int width, int height);
  LevelCoverage(int width, int height, int firstRow, int rows);

  // Raises each pixel near the stroke to the stroke's coverage there (max over everything
  // added since the last composite), drawn with the level's brush: the flattened centre line
  // (stroke_path.h) as segments whose width varies linearly along each, times the paper grain
  // for pencil and chalk; for an image brush, dabs along it. inkRadius: see inkWidthFactor.
  void add(const Stroke& stroke, const StrokeLevelStyle& look, double inkRadius, std::uint64_t seed);

  // Blends the colour over the image by the accumulated coverage, then clears it. With
  // fromBackground (`colour auto`) each pixel's colour is `colour` laid over the background's
  // pixel (over the image's own pixel where there is no background view).
  // The image (and background) are the window's rows.
  void compositeInto(const RgbaImageView& image, const StrokeColour& colour, bool fromBackground,
                     const BackgroundView& background);
  // The same without clearing: the same coverage blended into another image.
  void blendInto(const RgbaImageView& image, const StrokeColour& colour, bool fromBackground,
                 const BackgroundView& background) const;

  // Raises one pixel's coverage to `coverage` (frame coordinates, inside the window).
  void raise(int x, int y, float coverage);

 private:
  void addSegment(const PathVertex& a, const PathVertex& b, BrushKind kind, std::uint64_t seed);
  void addDabs(const std::vector<PathVertex>& path, double nominalWidth, const StrokeBrush& brush);
  void addDab(double cx, double cy, double tx, double ty, double width, const BrushImage& image);

  // The rows of the window whose pixel centres lie in [lo, hi] (first > last: none).
  void rowSpan(double lo, double hi, int& first, int& last) const;

  int width_;
  int height_;
  int firstRow_;
  int rows_;
  std::vector<float> coverage_;  // the window's rows
  std::vector<std::size_t> touched_;  // pixels with non-zero coverage, each once
};

}  // namespace npr::detail
