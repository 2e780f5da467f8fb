#pragma once
// The images the stroke pass works on, as views of memory the caller owns (POV-Ray's
// frame buffers). Both are row-major, top row first, no padding between rows.

#include <cstdint>

namespace npr {

// For every pixel the highest density level its ray reached: 0 = none, 1..n. Values above
// the style's number of levels count as the top level.
struct LevelMapView {
  const std::uint8_t* levels = nullptr;  // width * height entries
  int width = 0;
  int height = 0;
};

// Linear float RGBA, 4 floats per pixel (r, g, b, a), straight (not premultiplied) colour,
// a = opacity (1 = opaque, POV-Ray's usual output without +UA). Strokes are composited over
// what it holds; pixels outside the image are never touched.
struct RgbaImageView {
  float* pixels = nullptr;  // width * height * 4 floats
  int width = 0;
  int height = 0;
};

// For `colour auto`: per pixel the colour of what the pixel's ray sees behind the smoke, as
// POV-Ray's rgbft (5 floats: r, g, b, filter, transmit), the same size as the image drawn into.
// Empty (rgbft null): the image's own pixels stand for it.
struct BackgroundView {
  const float* rgbft = nullptr;  // width * height * 5 floats
  int width = 0;
  int height = 0;
};

}  // namespace npr
