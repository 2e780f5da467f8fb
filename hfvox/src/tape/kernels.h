// What each instruction computes, over a batch of points at once. The constant folder runs the
// same code on one point, so a folded constant is bit-for-bit what evaluation would give.
//
// Semantics follow the original HyperFun interpreter (EPS = 1e-6):
//   a / b        error when |b| < EPS
//   a ^ b        |a| < EPS: 0 (error when b <= EPS); b whole (b - floor(b) < EPS): repeated
//                multiplication by a, round(|b|) times, inverted when b < 0; otherwise
//                exp(b log a), error when a < 0
//   relations    1 or 0; a = b means |a - b| < EPS; and/or/not/if/while test |v| >= EPS
//   |  &  \      f1 + f2 ± sqrt(f1² + f2²) (alpha = 0); \ is f1 & -f2; the square root is
//                scaled when f1² + f2² would overflow or underflow, and where the sum cancels
//                (|result| < 1e-8 of the root) it is computed as 2 f1 f2 / (f1 + f2 ∓ root)
//   mod(a, b)    fmod(round(a), round(b)), error when round(b) = 0
//   int, frac    integer and fractional part with the sign of the argument (modf)
//   logd         log10; tan: error when |cos| < EPS (counted as division by zero)
//   round(v)     the original's rounding: ceil(v), minus 1 when ceil(v) - v > 0.5
// A point that hits an error gets the value 0 from that instruction.
#pragma once

#include <cstdint>

#include "tape/tape.h"

namespace hfvox::tape {

constexpr double kEps = 1e-6;

// The original interpreter's rounding of indices and mod arguments.
double hf_round(double v);

constexpr std::uint32_t error_bit(ErrorKind k) { return 1u << static_cast<unsigned>(k); }

// Runs one instruction that is not control flow over lanes [0, width) (width a multiple of
// kLaneMultiple); register r of lane i is regs[r * stride + i]. Library calls run only for
// lanes below n whose guard is set. scratch holds (Tape::lib_scratch + 1) * stride doubles
// (or is nullptr, for calls whose arguments are all constant: the constant folder).
void run_instruction(const Instr& in, double* regs, int stride, int width, int n,
                     std::uint32_t* err, lib::CallContext& ctx, double* scratch);

constexpr int kLaneMultiple = 8;

}  // namespace hfvox::tape
