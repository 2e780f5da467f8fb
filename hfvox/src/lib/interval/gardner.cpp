// Gardner's noise (hfNoiseG, hfA_NoiseG): the series of lib/primitives.cpp repeated on
// intervals, operation for operation, with interval.h's sine (exact range, widened for libm).
// Each coordinate enters two of the three factors, so the bound is not exact, but its width
// shrinks linearly with the box.
#include "lib/interval/bounds.h"
#include "lib/interval/interval_functions.h"

namespace hfvox::lib::inclusion {

using interval::sin;

Interval gardner_series(const Interval* x, const Interval& amp, const Interval& freq, const Interval& phase) {
  const Interval sx = sin(freq * x[0]), sy = sin(freq * x[1]), sz = sin(freq * x[2]);
  const Interval a1d = interval::divide(amp, Interval::point(1.17));
  const Interval k = Interval::point(1.35);
  const Interval serx = amp * sx + a1d * sin(interval::divide(freq * x[0], k) + phase * sz);
  const Interval sery = amp * sy + a1d * sin(interval::divide(freq * x[1], k) + phase * sx);
  const Interval serz = amp * sz + a1d * sin(interval::divide(freq * x[2], k) + phase * sy);
  return serx * sery * serz;
}

Interval noise_g(IntervalRef* args, int, IntervalContext&) {
  return gardner_series(array(args, 0), scalar(args, 1), scalar(args, 2), scalar(args, 3));
}

// (series - c_min) / (-2 c_min) with amplitude 1, as attributes.cpp's gardner_unit.
Interval a_noise_g(IntervalRef* args, int, IntervalContext&) {
  const double c = 2.17 / 1.17;
  const double c_min = -(c * c * c);
  const Interval series = gardner_series(array(args, 0), Interval::point(1.0), scalar(args, 1), scalar(args, 2));
  return interval::divide(series - Interval::point(c_min), Interval::point(-2.0 * c_min));
}

}  // namespace hfvox::lib::inclusion
