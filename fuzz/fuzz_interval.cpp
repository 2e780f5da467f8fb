// Fuzz target: the interval evaluator on random programs and boxes.
//
// The first bytes choose a program (random_program.h), the next a box (a centre and a width
// per coordinate from the table of awkward values) and points inside it (corners, and points
// placed by further bytes). Properties: every output's interval contains the value the batch
// evaluator gives at each of the points, and every error a point raises is among the errors
// the box says it may raise.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "hfvox/hfvox.h"
#include "random_program.h"

namespace {

[[noreturn]] void violated(const char* what, const std::string& source, const std::vector<hfvox::Interval>& box,
                           const std::vector<double>& point, int output, double value, const hfvox::Interval& bound) {
  std::fprintf(stderr, "property violated: %s\nprogram:\n%s\nbox:", what, source.c_str());
  for (const hfvox::Interval& b : box) std::fprintf(stderr, " [%.17g, %.17g]", b.lo, b.hi);
  std::fprintf(stderr, "\npoint:");
  for (double p : point) std::fprintf(stderr, " %.17g", p);
  std::fprintf(stderr, "\noutput %d = %.17g, bound [%.17g, %.17g]\n", output, value, bound.lo, bound.hi);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hfvox::fuzz::ByteSource bytes(data, size);
  const hfvox::fuzz::RandomProgram program = hfvox::fuzz::make_random_program(bytes);

  const std::unique_ptr<hfvox::Model> model = hfvox::fuzz::compile_random_model(bytes, program);
  if (!model) return 0;
  const int dims = model->info().x_dim, outs = model->output_count();
  std::vector<hfvox::Interval> box(dims), bound(outs);
  for (int d = 0; d < dims; ++d) {
    const double centre = bytes.number(), width = std::fabs(bytes.number());
    double lo = centre - width * (bytes.byte() / 255.0), hi = centre + width * (bytes.byte() / 255.0);
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo <= hi)) lo = hi = centre;
    if (!std::isfinite(centre)) return 0;
    box[d] = {lo, hi};
  }
  const std::uint32_t may = model->make_interval_evaluator()->evaluate(box.data(), bound.data());

  // Corners, then points placed by the bytes.
  std::vector<std::vector<double>> points;
  for (int c = 0; c < (1 << dims); ++c) {
    std::vector<double> p(dims);
    for (int d = 0; d < dims; ++d) p[d] = (c >> d) & 1 ? box[d].hi : box[d].lo;
    points.push_back(p);
  }
  for (int k = 0; k < 8; ++k) {
    std::vector<double> p(dims);
    for (int d = 0; d < dims; ++d) p[d] = std::fmin(box[d].hi, box[d].lo + (box[d].hi - box[d].lo) * (bytes.byte() / 255.0));
    points.push_back(p);
  }
  const int n = static_cast<int>(points.size());
  std::vector<double> coords(std::size_t(dims) * n), out(std::size_t(outs) * n);
  std::vector<std::uint32_t> errors(n);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < dims; ++d) coords[std::size_t(d) * n + i] = points[i][d];
  model->make_evaluator()->evaluate(coords.data(), n, out.data(), errors.data());
  for (int i = 0; i < n; ++i) {
    for (int o = 0; o < outs; ++o) {
      const double v = out[std::size_t(o) * n + i];
      if (!bound[o].contains(v))
        violated("an interval contains the value at every point of its box", program.source, box, points[i], o, v,
                 bound[o]);
    }
    if ((errors[i] & ~may) != 0)
      violated("every error of a point is among its box's possible errors", program.source, box, points[i], -1,
               double(errors[i]), {double(may), double(may)});
  }
  return 0;
}
