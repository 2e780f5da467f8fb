#pragma once
// Brush images from files (PNG, TIFF, EXR and whatever else OpenImageIO reads): the coverage is
// the image's alpha channel when it has one, else its luminance (Rec. 709 weights of r, g, b,
// or the one grey channel), values as stored, clamped to [0, 1].
//
// OpenImageIO's dependencies take about half a second to load, so its code is a module
// (npr_images.so) loaded on the first brush file: scenes without one never load it.

#include <stdexcept>
#include <string>

#include "npr/stroke_brush.h"

namespace npr {

struct BrushImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The largest brush image side accepted: a dab is drawn a few pixels high.
constexpr int kMaxBrushImageSide = 4096;

// Reads the file; throws BrushImageError with a message that names the file and the problem
// (cannot be opened, not an image, too large, or the image module cannot be loaded).
BrushImage readBrushImage(const std::string& path);

}  // namespace npr
