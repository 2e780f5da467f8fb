#include "eval/point_kernel.h"

#include <algorithm>

namespace hfvox::eval {

PointKernel::PointKernel(const lib::NoiseTables* noise) : ctx_(noise) {
  instr_.a = 0;
  instr_.b = 1;
  instr_.c = 2;
  instr_.dst = 3;
  instr_.guard = -1;
}

void PointKernel::run(tape::Op op, int imm, int n, const double* a, const double* b, const double* c,
                      double* out) {
  instr_.op = op;
  instr_.imm = imm;
  const double* in[3] = {a, b, c};
  for (int r = 0; r < 3; ++r) {
    if (in[r] == nullptr) {
      std::fill_n(regs_[r], kPoints, 0.0);
      continue;
    }
    std::copy_n(in[r], n, regs_[r]);
    std::fill(regs_[r] + n, regs_[r] + kPoints, in[r][0]);  // padding lanes: a valid input
  }
  tape::run_instruction(instr_, &regs_[0][0], kPoints, kPoints, n, errors_, ctx_, nullptr);
  std::copy_n(regs_[3], n, out);
}

double PointKernel::at(tape::Op op, double a, int imm) {
  double out;
  run(op, imm, 1, &a, nullptr, nullptr, &out);
  return out;
}

double PointKernel::at(tape::Op op, double a, double b) {
  double out;
  run(op, 0, 1, &a, &b, nullptr, &out);
  return out;
}

}  // namespace hfvox::eval
