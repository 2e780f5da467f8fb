#include "stroke_keep.h"

namespace npr::detail {

std::uint64_t mixBits(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

StrokeKeepChooser::StrokeKeepChooser(const StrokeStyle& style)
    : keep_(style.keep), seed_(style.seed), coherent_(style.coherent), stream_(style.seed) {}

bool StrokeKeepChooser::keep(int level, std::uint64_t key) {
  if (level <= 1) return true;
  const double u = coherent_ ? unitInterval(mixBits(mixBits(mixBits(seed_) ^ std::uint64_t(level)) ^ key))
                             : unitInterval(stream_());
  return u < keep_;
}

}  // namespace npr::detail
