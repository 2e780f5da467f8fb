// interval.h's convention that whole() also stands for "may be NaN": every operation that turns
// a NaN operand into NaN answers whole() for a whole() operand, and sin and cos, which turn an
// infinite operand into NaN, answer whole() where a bound is infinite.
#include <gtest/gtest.h>

#include "interval/interval.h"

namespace hfvox::interval {
namespace {

TEST(IntervalArithmetic, AWholeOperandStaysWholeThroughEveryOperationThatPassesNaNOn) {
  const Interval w = Interval::whole(), one{1.0, 2.0};
  for (const Interval& r : {sqr(w), abs(w), min(w, one), max(one, w), sqrt_nonneg(w), exp(w), log_pos(w), atan(w),
                            atan2(w, one), atan2(one, w), sin(w), cos(w)})
    EXPECT_TRUE(r.is_whole());
}

TEST(IntervalArithmetic, SineAndCosineOfAnIntervalWithAnInfiniteBoundAreWhole) {
  EXPECT_TRUE(sin(Interval{0.0, Interval::kInf}).is_whole());
  EXPECT_TRUE(cos(Interval{-Interval::kInf, 0.0}).is_whole());
  // Finite but huge intervals are bounded: sin and cos of a finite value are.
  EXPECT_LE(sin(Interval{0.0, 1e300}).hi, 1.0 + 1e-15);
}

}  // namespace
}  // namespace hfvox::interval
