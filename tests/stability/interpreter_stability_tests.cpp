// Hard cases of the interpreter's arithmetic (issue 8, part 2), through hfvox::Model on small
// programs: powers and divisions at the original's EPS (1e-6), 0^0, negative bases, and the
// R-functions where their plain formula cancels.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_util.h"

namespace {

using hfvox::ErrorKind;
using hfvox::test::at;
using hfvox::test::Point;

TEST(DivisionNearEps, IsExactAtEpsAndAboveAndAFlaggedFiniteZeroBelow) {
  for (double b : {1e-6, -1e-6, 1.000001e-6, 3e-6}) {
    Point p = at("x[1] / x[2]", {1, b, 0});
    EXPECT_EQ(p.errors, 0u) << b;
    EXPECT_EQ(p.values[0], 1 / b) << b;
  }
  for (double b : {0.999999e-6, -0.999999e-6, 1e-300, 0.0, -0.0}) {
    Point p = at("x[1] / x[2]", {1, b, 0});
    EXPECT_TRUE(p.has(ErrorKind::DivisionByZero)) << b;
    EXPECT_EQ(p.values[0], 0.0) << b;
  }
}

TEST(DivisionNearEps, AQuotientBeyondTheDoubleRangeIsAnOverflowErrorNotInfinity) {
  Point p = at("x[1] / x[2]", {1e303, 2e-6, 0});
  EXPECT_TRUE(p.has(ErrorKind::Overflow));
  EXPECT_TRUE(std::isfinite(p.values[0]));
}

TEST(PowersNearEps, APositiveBaseIsContinuousAcrossTheWholeNumberWindow) {
  // Within EPS above a whole exponent the original multiplies; the values on both sides agree
  // with the real power to the exponent's own change.
  for (double a : {0.5, 2.0, 10.0})
    for (double delta : {-2e-6, -1e-6, -4e-7, 0.0, 4e-7, 0.999e-6, 1e-6, 2e-6}) {
      Point p = at("x[1] ^ x[2]", {a, 3 + delta, 0});
      EXPECT_EQ(p.errors, 0u) << a << " " << delta;
      EXPECT_NEAR(p.values[0], std::pow(a, 3.0), std::fabs(std::pow(a, 3.0) * std::log(a)) * 2.1e-6) << a << " " << delta;
    }
}

TEST(PowersNearEps, ANegativeBaseIsWholeOnlyWithinEpsAboveAWholeExponentAsInTheOriginal) {
  // The original's test is b - floor(b) < EPS: 3 + 4e-7 is whole, 3 - 4e-7 is not.
  Point above = at("x[1] ^ x[2]", {-2, 3 + 4e-7, 0});
  EXPECT_EQ(above.errors, 0u);
  EXPECT_EQ(above.values[0], -8.0);
  Point below = at("x[1] ^ x[2]", {-2, 3 - 4e-7, 0});
  EXPECT_TRUE(below.has(ErrorKind::PowDomain));
  EXPECT_EQ(below.values[0], 0.0);
  Point negative = at("x[1] ^ x[2]", {-2, -3 + 4e-7, 0});  // floor is -3: whole, 1 / (-2)^3
  EXPECT_EQ(negative.errors, 0u);
  EXPECT_EQ(negative.values[0], -0.125);
}

TEST(PowersNearEps, BasesEitherSideOfEpsGiveZeroOrTheTruePower) {
  for (const char* e : {"2", "2.5", "x[2]"}) {
    const std::string expr = std::string("x[1] ^ ") + e;
    Point below = at(expr, {0.999e-6, 2.5, 0});
    EXPECT_EQ(below.errors, 0u) << expr;
    EXPECT_EQ(below.values[0], 0.0) << expr;
    Point above = at(expr, {1.001e-6, 2.5, 0});
    EXPECT_EQ(above.errors, 0u) << expr;
    const double exponent = std::string(e) == "2" ? 2.0 : 2.5;
    EXPECT_NEAR(above.values[0], std::pow(1.001e-6, exponent), 1e-14 * std::pow(1.001e-6, exponent)) << expr;
  }
}

TEST(PowersNearEps, ZeroToTheZeroIsAPowDomainErrorWithAFiniteValueInEveryForm) {
  // A literal (folded at compile time), a constant exponent (PowInt) and a variable one.
  for (const char* expr : {"0 ^ 0", "x[1] ^ 0", "x[1] ^ x[2]", "x[1] ^ (x[2] * 2)"}) {
    Point p = at(expr, {0, 0, 0});
    EXPECT_TRUE(p.has(ErrorKind::PowDomain)) << expr;
    EXPECT_TRUE(std::isfinite(p.values[0])) << expr;
  }
}

TEST(NegativeBases, WholeExponentsKeepTheSignEvenWhenHugeAndRealOnesAreErrors) {
  EXPECT_EQ(at("x[1] ^ x[2]", {-1, 1e6, 0}).values[0], 1.0);
  EXPECT_EQ(at("x[1] ^ x[2]", {-1, 1e6 + 1, 0}).values[0], -1.0);
  EXPECT_EQ(at("x[1] ^ 65", {-1, 0, 0}).values[0], -1.0);
  EXPECT_EQ(at("x[1] ^ (-3)", {-0.5, 0, 0}).values[0], -8.0);
  Point cube_root = at("x[1] ^ (1 / 3)", {-8, 0, 0});  // no real-valued odd root in HyperFun
  EXPECT_TRUE(cube_root.has(ErrorKind::PowDomain));
  EXPECT_TRUE(std::isfinite(cube_root.values[0]));
  Point huge = at("x[1] ^ x[2]", {-10, 401, 0});
  EXPECT_TRUE(huge.has(ErrorKind::Overflow));
  EXPECT_TRUE(std::isfinite(huge.values[0]));
}

TEST(RFunctions, KeepTheSignOfAnArgumentBelowTheOtherArgumentsRounding) {
  // x + y -/+ sqrt(x^2 + y^2) cancels to 0 when |y| is below x's rounding: a point outside one
  // operand (y < 0) must stay outside the intersection, one inside (y > 0) inside the union.
  struct Case { double x, y; } cases[] = {{1, -1e-17}, {1e200, -1e-200}, {1e-100, -1e-130}, {-1e-17, 1}};
  for (const Case& c : cases) {
    const double small = std::fabs(c.x) < std::fabs(c.y) ? c.x : c.y;  // the dominant term's partner
    const double inter = at("x[1] & x[2]", {c.x, c.y, 0}).values[0];
    if (small < 0) {
      EXPECT_LT(inter, 0.0) << c.x << " & " << c.y;
      EXPECT_NEAR(inter / small, 1.0, 1e-12) << c.x << " & " << c.y;  // = min(x, y) to first order
    }
    const double uni = at("x[1] | x[2]", {-c.x, -c.y, 0}).values[0];  // the mirror case
    EXPECT_GT(uni, 0.0) << -c.x << " | " << -c.y;
    EXPECT_NEAR(uni / -small, 1.0, 1e-12) << -c.x << " | " << -c.y;
    const double sub = at("x[1] \\ x[2]", {c.x, -c.y, 0}).values[0];  // x & -(-y)
    if (small < 0) {
      EXPECT_LT(sub, 0.0) << c.x << " \\ " << -c.y;
    }
  }
}

TEST(RFunctions, BothArgumentsZeroOrOfEqualHugeAndTinyMagnitudeStayFiniteAndExact) {
  EXPECT_EQ(at("x[1] & x[2]", {-0.0, 0, 0}).values[0], 0.0);
  EXPECT_EQ(at("x[1] | x[2]", {0, -0.0, 0}).values[0], 0.0);
  for (double m : {1e-300, 1e-150, 1e150, 1e300}) {
    const Point u = at("x[1] | x[2]", {m, m, 0}), i = at("x[1] & x[2]", {m, -m, 0});
    EXPECT_EQ(u.errors, 0u) << m;
    EXPECT_NEAR(u.values[0] / m, 2 + std::sqrt(2.0), 1e-14) << m;
    EXPECT_NEAR(i.values[0] / m, -std::sqrt(2.0), 1e-14) << m;
  }
}

}  // namespace
