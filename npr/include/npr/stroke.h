#pragma once
// One stroke of the stroke method: a quadratic Bezier curve between two neighbouring contour
// points of one density level (thesis Figure 8), plus what the drawing and the tests need.

#include <cstdint>

namespace npr {

// Image coordinates in pixels: x to the right, y down, the image is [0, W] x [0, H], pixel
// (i, j) covers [i, i + 1] x [j, j + 1] and has its centre at (i + 0.5, j + 0.5).
struct StrokePoint {
  double x = 0.0;
  double y = 0.0;
};

// Which contour line a stroke belongs to, and so which way it bows (away from the region):
// Left_Line strokes to -x, Right_Line strokes to +x, a top line up (-y), a bottom line down.
enum class StrokeSide : std::uint8_t { Left, Right, Top, Bottom };

struct Stroke {
  int level = 1;  // 1..n, the density level whose contour this is
  StrokeSide side = StrokeSide::Left;
  StrokePoint start;    // contour point (on the level-region boundary)
  StrokePoint control;  // Bezier control point, displaced outward
  StrokePoint end;      // contour point
  float width = 1.0f;   // pixels, from the style
  bool kept = true;     // drawn? (false: dropped by the `keep` choice of a deeper level)
  // Where the stroke sits on its contour, independent of the frame: kind of piece, side, its
  // sample interval (row / spacing_k) and its rank among the level's runs on that row, left to
  // right. Strokes of two frames with equal (level, key) are "the same stroke"; the coherent
  // keep choice is a hash of (seed, level, key).
  std::uint64_t key = 0;
};

}  // namespace npr
