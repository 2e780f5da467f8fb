#pragma once
// Brushes of npr_strokes: how a stroke's coverage is laid down along its curve.
//   plain   the anti-aliased line of constant (or tapered) width
//   pencil  the same line on grainy paper: coverage thinned by a fixed paper grain
//   ink     a smooth line whose width follows the curve's curvature (thicker in tight bends)
//   chalk   a dry line that marks only the raised grain of the paper: gaps where it is low
//   image   a brush image (its coverage) stamped along the curve, rotated with it, its height
//           scaled to the stroke width, one dab every `spacing` widths

#include <memory>
#include <string>
#include <vector>

namespace npr {

// A brush image as coverage in [0, 1], row-major, top row first, with a box-filtered pyramid
// (each level half the size of the one before, down to 1 x 1) so that a dab drawn a few
// pixels high from a large image is averaged, not point-sampled.
class BrushImage {
 public:
  // Throws std::invalid_argument for an empty size, a size that does not match the values, or
  // values that are not finite; values are clamped to [0, 1].
  BrushImage(int width, int height, std::vector<float> coverage);

  int width() const { return levels_[0].width; }
  int height() const { return levels_[0].height; }
  float at(int x, int y) const { return levels_[0].values[std::size_t(y) * std::size_t(width()) + std::size_t(x)]; }

  // Coverage at (u, v) in texels of the full-size image (texel (i, j) spans [i, i + 1] x
  // [j, j + 1]; 0 outside the image), averaged over about `texelsPerSample` texels: bilinear in
  // the two pyramid levels around that footprint, blended linearly between them.
  float sample(double u, double v, double texelsPerSample) const;

 private:
  struct Level {
    int width = 0;
    int height = 0;
    std::vector<float> values;
  };
  float bilinear(const Level& level, double u, double v) const;
  std::vector<Level> levels_;
};

enum class BrushKind { Plain, Pencil, Ink, Chalk, Image };

struct StrokeBrush {
  BrushKind kind = BrushKind::Plain;
  std::shared_ptr<const BrushImage> image;  // kind Image only
  std::string name;                         // the file (kind Image), for messages
  double spacing = 0.25;                    // kind Image: distance between dabs, of the width
};

// The keyword of a brush kind: "plain", "pencil", "ink", "chalk", "image".
const char* brushKindName(BrushKind kind);

}  // namespace npr
