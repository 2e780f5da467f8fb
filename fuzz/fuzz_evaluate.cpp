// Fuzz target: the evaluator on random programs and points.
//
// The first bytes choose a program (random_program.h), the rest the points (and the
// parameters a[1], a[2]). Properties: a program that compiles evaluates without crash or UB
// (ASan, UBSan), every output (f, s[1], s[2]) of every point is finite whatever the point
// (the evaluator's contract: run-time errors are flagged, never a NaN or an infinity), the
// step limit stops runaway loops, and the same point gives the same values whether evaluated
// alone or inside a batch.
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

void require(bool ok, const char* what, const std::string& source) {
  if (!ok) {
    std::fprintf(stderr, "property violated: %s\nprogram:\n%s\n", what, source.c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hfvox::fuzz::ByteSource bytes(data, size);
  const hfvox::fuzz::RandomProgram program = hfvox::fuzz::make_random_program(bytes);

  const std::unique_ptr<hfvox::Model> model = hfvox::fuzz::compile_random_model(bytes, program);
  if (!model) return 0;
  const std::unique_ptr<hfvox::Evaluator> ev = model->make_evaluator();

  const int n = 1 + bytes.below(16);
  const int dims = model->info().x_dim;
  std::vector<double> coords(std::size_t(dims) * n);
  for (int d = 0; d < dims; ++d)
    for (int i = 0; i < n; ++i) coords[std::size_t(d) * n + i] = bytes.number();
  const int outs = model->output_count();
  std::vector<double> out(std::size_t(outs) * n, -7.0);
  std::vector<std::uint32_t> errors(n, 0);
  ev->evaluate(coords.data(), n, out.data(), errors.data());
  for (double v : out) require(std::isfinite(v), "every output is finite", program.source);

  // The last point alone gives what it gave in the batch.
  std::vector<double> one(dims), single(outs);
  for (int d = 0; d < dims; ++d) one[d] = coords[std::size_t(d) * n + (n - 1)];
  std::uint32_t err1 = 0;
  ev->evaluate(one.data(), 1, single.data(), &err1);
  for (int o = 0; o < outs; ++o)
    require(single[o] == out[std::size_t(o) * n + (n - 1)] ||
                (std::isnan(single[o]) && std::isnan(out[std::size_t(o) * n + (n - 1)])),
            "a point's values do not depend on the batch", program.source);
  require(err1 == errors[n - 1], "a point's errors do not depend on the batch", program.source);
  return 0;
}
