// One operation's batch kernel run on a handful of points: how the interval evaluator gets the
// values an operation gives at the ends of its pieces or the corners of a box, bit for bit as
// the batch evaluator computes them (it runs the very same kernel, tape/kernels.cpp).
#pragma once

#include <cstdint>

#include "lib/library.h"
#include "tape/kernels.h"

namespace hfvox::eval {

class PointKernel {
 public:
  static constexpr int kPoints = tape::kLaneMultiple;

  explicit PointKernel(const lib::NoiseTables* noise);

  // out[i] = the value of `op` (with immediate `imm`) at a[i] (and b[i], c[i] where it takes
  // them) for i < n <= kPoints. Not for control flow or library calls. Errors are not reported:
  // the caller knows where the operation fails.
  void run(tape::Op op, int imm, int n, const double* a, const double* b, const double* c, double* out);

  // The common cases: one value of a unary or binary operation.
  double at(tape::Op op, double a, int imm = 0);
  double at(tape::Op op, double a, double b);

 private:
  alignas(64) double regs_[4][kPoints] = {};
  std::uint32_t errors_[kPoints] = {};
  lib::CallContext ctx_;
  tape::Instr instr_;
};

}  // namespace hfvox::eval
