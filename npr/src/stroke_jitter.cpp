#include "stroke_jitter.h"

#include <cmath>

#include "stroke_keep.h"

namespace npr::detail {
namespace {

void move(StrokePoint& p, double jitter, std::uint64_t hash) {
  const double r = jitter * std::sqrt(unitInterval(mixBits(hash)));
  const double angle = 6.283185307179586 * unitInterval(mixBits(hash ^ 0x5bd1e995u));
  p.x += r * std::cos(angle);
  p.y += r * std::sin(angle);
}

}  // namespace

Stroke jitteredStroke(const Stroke& stroke, double jitter, std::uint64_t seed, std::uint64_t identity) {
  Stroke s = stroke;
  if (jitter <= 0.0) return s;
  // A salt of its own, so the shake is independent of the keep choice made from the same key.
  const std::uint64_t base = mixBits(mixBits(mixBits(seed ^ 0x6a09e667f3bcc908ull) ^ std::uint64_t(stroke.level)) ^ identity);
  move(s.start, jitter, base + 1);
  move(s.control, jitter, base + 2);
  move(s.end, jitter, base + 3);
  return s;
}

}  // namespace npr::detail
