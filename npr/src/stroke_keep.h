#pragma once
// The random keep/drop choice of strokes on deeper levels (thesis 5.1: "for the isosurfaces
// other than the most outside one, we specify the number of strokes at random").

#include <cstdint>
#include <random>

#include "npr/stroke_style.h"

namespace npr::detail {

class StrokeKeepChooser {
 public:
  explicit StrokeKeepChooser(const StrokeStyle& style);

  // Whether the stroke with this contour key on this level is drawn. Level 1 always is. In
  // coherent mode the answer depends on (seed, level, key) only; otherwise it is the next
  // number of one stream, so the order of the calls matters.
  bool keep(int level, std::uint64_t key);

 private:
  double keep_;
  std::uint64_t seed_;
  bool coherent_;
  std::mt19937_64 stream_;
};

// A 64-bit mix with good avalanche (the splitmix64 finaliser), for hashing keys.
std::uint64_t mixBits(std::uint64_t x);

// The top 53 bits as a double in [0, 1): the same on every platform (unlike the standard
// distributions, whose algorithms are left to the library).
inline double unitInterval(std::uint64_t bits) { return double(bits >> 11) * 0x1.0p-53; }

}  // namespace npr::detail
