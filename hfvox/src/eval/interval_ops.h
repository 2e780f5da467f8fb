// The inclusion function of every built-in operation of the tape (all but library calls and
// control flow, which the interval evaluator handles itself).
//
// For operand intervals a, b, c, bound_operation returns an interval holding every value the
// batch kernel (tape/kernels.cpp) gives for operands inside them — errors included: where an
// operation fails it gives 0, so 0 is then inside too — and adds to may_raise the error kinds
// it may raise there. How each family is bounded:
//   +, -, *, /, sqrt      endpoint arithmetic (correctly rounded, so monotone: exact bounds);
//                         a divisor with |b| < EPS contributes the value 0 and the error
//   relations, logic      exactly {0}, {1} or [0, 1] from the operands' bounds
//   R-functions           monotone in each operand (the union's derivative 1 + x/r >= 0): the
//                         kernel's values at the lower and upper corners, widened by the
//                         rounding of x + y ± sqrt(x² + y²), an absolute 32 eps (|x| + |y|)
//   powers                split at |base| < EPS and by the base's sign, where the computed
//                         power is monotone; exp(e log a) widened by its error (|e log a| + 2) ulps
//   sin, cos, atan2       exact ranges: crests, troughs and the branch cut looked for
//   other functions       monotone pieces, the kernel's values at their ends widened by
//                         kLibmUlps (SLEEF's error is under 1 ulp but not monotone)
//   floor, round, mod, arrays with run-time indices: from the rounded index or argument bounds
// Any operand that may be NaN (the whole line) makes an arithmetic result whole.
#pragma once

#include <cstdint>

#include "eval/point_kernel.h"
#include "interval/interval.h"
#include "tape/tape.h"

namespace hfvox::eval {

// regs: the interval of every register (the instruction's operands are regs[in.a], ...).
Interval bound_operation(const tape::Instr& in, const Interval* regs, PointKernel& kernel,
                         std::uint32_t& may_raise);

// Whether a value compares as true in a condition (|v| >= EPS) or a mask is set (v != 0), for
// every value of an interval: surely, surely not, or either.
enum class Truth { No, Yes, Maybe };
Truth condition_truth(const Interval& v);
Truth mask_truth(const Interval& m);
Interval truth_interval(Truth t);  // [0,0], [1,1] or [0,1]

}  // namespace hfvox::eval
