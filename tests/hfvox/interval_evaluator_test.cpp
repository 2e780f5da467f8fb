// The interval evaluator: for every box, each output's interval contains the value the batch
// evaluator gives at every point of the box, and every error a point raises is among the box's
// possible errors; where the model is simple, the bounds are exact.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "test_util.h"

namespace hfvox::test {
namespace {

struct Box {
  std::vector<Interval> x;
};

// Random boxes of many sizes and places: points, tiny, unit, huge, around 0 and around `focus`
// (where an operation changes its rule: EPS, a pole, an integer).
Box random_box(std::mt19937_64& rng, int dim, double focus) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  static const double widths[] = {0.0, 1e-9, 1e-6, 1e-3, 0.1, 1.0, 10.0, 1e4};
  static const double scales[] = {1e-7, 1e-3, 1.0, 5.0, 100.0, 1e6};
  Box b;
  for (int d = 0; d < dim; ++d) {
    const double w = widths[rng() % 8];
    double c;
    switch (rng() % 3) {
      case 0: c = focus + (u(rng) - 0.5) * 4e-6; break;
      case 1: c = (u(rng) - 0.5) * 2 * scales[rng() % 6]; break;
      default: c = std::round((u(rng) - 0.5) * 20) + (rng() % 2 ? 0.0 : 0.5); break;
    }
    b.x.push_back({c - w * u(rng), c + w * u(rng)});
  }
  return b;
}

// Points inside a box: its corners and random points.
std::vector<std::vector<double>> points_in(std::mt19937_64& rng, const Box& b, int random_points) {
  const int dim = static_cast<int>(b.x.size());
  std::vector<std::vector<double>> pts;
  for (int corner = 0; corner < (1 << dim); ++corner) {
    std::vector<double> p(dim);
    for (int d = 0; d < dim; ++d) p[d] = (corner >> d) & 1 ? b.x[d].hi : b.x[d].lo;
    pts.push_back(p);
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < random_points; ++i) {
    std::vector<double> p(dim);
    for (int d = 0; d < dim; ++d) p[d] = std::min(b.x[d].hi, b.x[d].lo + u(rng) * (b.x[d].hi - b.x[d].lo));
    pts.push_back(p);
  }
  return pts;
}

std::string describe(const Box& b) {
  std::string s;
  char buf[96];
  for (const Interval& i : b.x) {
    std::snprintf(buf, sizeof buf, "[%.17g, %.17g] ", i.lo, i.hi);
    s += buf;
  }
  return s;
}

// Checks the property on `boxes` random boxes of the model; returns the number of boxes whose
// outputs were all finite (so a test can insist that the bounds are not trivially infinite).
// HFNPR_STRESS=K runs K times as many boxes (for a longer search than CI's).
int stress_factor() {
  const char* s = std::getenv("HFNPR_STRESS");
  return s ? std::max(1, std::atoi(s)) : 1;
}

int check_contains(const std::string& source, int boxes, double focus = 0.0, CompileOptions opt = {}) {
  boxes *= stress_factor();
  Model m = Model::compile(source, "interval_test.hf", opt);
  auto iv = m.make_interval_evaluator();
  const int dim = m.info().x_dim, outs = m.output_count();
  std::mt19937_64 rng(12345);
  int bounded = 0;
  std::vector<Interval> bound(outs);
  for (int n = 0; n < boxes; ++n) {
    const Box b = random_box(rng, dim, focus);
    const std::uint32_t may = iv->evaluate(b.x.data(), bound.data());
    bool all_finite = true;
    for (const Interval& i : bound) all_finite &= i.lo > -DBL_MAX && i.hi < DBL_MAX;
    bounded += all_finite;
    const auto pts = points_in(rng, b, 24);
    const auto values = run(source, pts, opt);
    for (size_t p = 0; p < pts.size(); ++p) {
      for (int o = 0; o < outs; ++o) {
        const double v = values[p].values[o];
        if (!bound[o].contains(v)) {
          ADD_FAILURE() << source << "\nbox " << describe(b) << "\npoint " << p << ": output " << o << " = " << v
                        << " outside [" << bound[o].lo << ", " << bound[o].hi << "]";
          return bounded;
        }
      }
      if ((values[p].errors & ~may) != 0) {
        ADD_FAILURE() << source << "\nbox " << describe(b) << "\npoint " << p << " raised errors " << values[p].errors
                      << " the box did not flag (" << may << ")";
        return bounded;
      }
    }
  }
  return bounded;
}

std::string two_arg_model(const std::string& expr) { return "my_model(x[2], a[1]) {\nmy_model = " + expr + ";\n}\n"; }

// Relations and logic appear in conditions only: the model picks x[1] or x[2] by the condition.
std::string condition_model(const std::string& cond) {
  return "my_model(x[2], a[1]) {\nif " + cond + " then y = x[1] + 1; else y = x[2] - 1; endif;\nmy_model = y;\n}\n";
}

struct Case {
  const char* expr;
  double focus;
};

class EveryOperation : public ::testing::TestWithParam<Case> {};

TEST_P(EveryOperation, AnIntervalContainsTheValueAtEveryPointOfItsBox) {
  const std::string expr = GetParam().expr;
  const bool condition = expr.rfind("if ", 0) == 0;
  const std::string source = condition ? condition_model(expr.substr(3)) : two_arg_model(expr);
  const int bounded = check_contains(source, 400, GetParam().focus);
  EXPECT_GT(bounded, 0) << "some boxes should get finite bounds";
}

INSTANTIATE_TEST_SUITE_P(
    Operations, EveryOperation,
    ::testing::Values(
        Case{"x[1] + x[2]", 0}, Case{"x[1] - x[2]", 0}, Case{"x[1] * x[2]", 0}, Case{"x[1] / x[2]", 1e-6},
        Case{"-x[1]", 0}, Case{"x[1] ^ x[2]", 1e-6}, Case{"x[1] ^ 2", 1e-6}, Case{"x[1] ^ 3", 0},
        Case{"x[1] ^ -2", 1e-6}, Case{"x[1] ^ 0", 1e-6}, Case{"x[1] ^ 0.5", 0}, Case{"x[1] ^ -1.5", 1e-6},
        Case{"x[1] ^ 70", 1}, Case{"2.5 ^ x[1]", 0}, Case{"x[1] | x[2]", 0}, Case{"x[1] & x[2]", 0},
        Case{"x[1] \\ x[2]", 0}, Case{"if x[1] < x[2]", 0}, Case{"if x[1] > x[2]", 0}, Case{"if x[1] <= x[2]", 0},
        Case{"if x[1] >= x[2]", 0}, Case{"if x[1] = x[2]", 1e-6}, Case{"if x[1] /= x[2]", 1e-6},
        Case{"if x[1] and x[2]", 1e-6}, Case{"if x[1] or x[2]", 1e-6}, Case{"if not x[1]", 1e-6}, Case{"sqrt(x[1])", 0},
        Case{"exp(x[1])", 0}, Case{"log(x[1])", 0}, Case{"logd(x[1])", 0}, Case{"sin(x[1])", 1.5707963267948966},
        Case{"cos(x[1])", 3.141592653589793}, Case{"tan(x[1])", 1.5707963267948966}, Case{"asin(x[1])", 1},
        Case{"acos(x[1])", -1}, Case{"atan(x[1])", 0}, Case{"atan2(x[1], x[2])", 0}, Case{"abs(x[1])", 0},
        Case{"sinh(x[1])", 0}, Case{"cosh(x[1])", 0}, Case{"tanh(x[1])", 0}, Case{"sign(x[1])", 0},
        Case{"mod(x[1], x[2])", 0.5}, Case{"max(x[1], x[2])", 0}, Case{"min(x[1], x[2])", 0},
        Case{"ceil(x[1])", 0.5}, Case{"floor(x[1])", 0.5}, Case{"int(x[1])", 0.5}, Case{"frac(x[1])", 0.5},
        Case{"exp(x[1]) * x[2] - sqrt(abs(x[2])) / (x[1] + 2)", 0}, Case{"(x[1] & x[2]) | (x[1] * x[2] & -x[1])", 0}));

TEST(IntervalControlFlow, ABranchTheBoxMayTakeEitherWayGivesTheHullOfBoth) {
  check_contains("my_model(x[2], a[1]) {\nif x[1] > x[2] then y = x[1] * 2; else y = -x[2] - 1; endif;\nmy_model = y;\n}\n", 400);
}

TEST(IntervalControlFlow, ALoopIsIteratedUntilNoPointOfTheBoxStillRuns) {
  CompileOptions opt;
  opt.max_steps = 2000;  // boxes reach 1e6: points beyond the limit raise it, and the box must say so
  check_contains("my_model(x[2], a[1]) {\nn = 0; acc = 0;\nwhile n < x[1] loop acc = acc + x[2] * n; n = n + 1; endloop;\nmy_model = acc;\n}\n",
                 200, 0.0, opt);
}

TEST(IntervalControlFlow, ArraysReadWithARunTimeIndexHoldEveryElementTheIndexMayReach) {
  check_contains("my_model(x[2], a[1]) {\narray v[4];\nv = [x[2], 2, -3, x[2] * x[2]];\nmy_model = v[x[1]];\n}\n", 400, 2.5);
  check_contains("my_model(x[2], a[1]) {\narray v[3];\nv = [1, 2, 3];\nv[x[1]] = x[2];\nmy_model = v[1] + 10 * v[2];\n}\n", 400, 1.5);
}

TEST(IntervalControlFlow, ObjectsCallingObjectsAreBoundedThroughTheCall) {
  check_contains("ball(x[2], a[1]) {\nball = a[1] - x[1] * x[1] - x[2] * x[2];\n}\n"
                 "my_model(x[2], a[1]) {\narray r[1];\nr[1] = 2;\nmy_model = ball(x, r) | (x[1] - 1);\n}\n",
                 400);
}

TEST(IntervalControlFlow, ARunawayLoopMayRaiseTheStepLimitAndNothingElseIsPromised) {
  CompileOptions opt;
  opt.max_steps = 1000;
  Model m = Model::compile("my_model(x[2], a[1]) {\ni = 0;\nwhile x[1] > -1 loop i = i + 1; endloop;\nmy_model = i;\n}\n", "t.hf", opt);
  auto iv = m.make_interval_evaluator();
  Interval box[2] = {{0, 1}, {0, 1}}, out[1];
  EXPECT_TRUE(iv->evaluate(box, out) & (1u << static_cast<int>(ErrorKind::StepLimit)));
  check_contains("my_model(x[2], a[1]) {\ni = 0;\nwhile x[1] > 0 loop i = i + 1; endloop;\nmy_model = i;\n}\n", 100, 0, opt);
}

// ---- exact where the model is simple ----
std::vector<Interval> bounds(const std::string& source, std::vector<Interval> box, std::uint32_t* may = nullptr) {
  Model m = Model::compile(source, "t.hf", {});
  std::vector<Interval> out(m.output_count());
  const std::uint32_t e = m.make_interval_evaluator()->evaluate(box.data(), out.data());
  if (may) *may = e;
  return out;
}

TEST(IntervalBounds, PolynomialsOfOneVariablePerTermAreExact) {
  const auto r = bounds(two_arg_model("x[1] * x[1] + x[2]"), {{2, 3}, {-1, 1}});
  EXPECT_EQ(r[0].lo, 3.0);
  EXPECT_EQ(r[0].hi, 10.0);
}

TEST(IntervalBounds, AConstantModelIsAPoint) {
  const auto r = bounds(two_arg_model("1 + 2 * 3"), {{-5, 5}, {-5, 5}});
  EXPECT_EQ(r[0].lo, 7.0);
  EXPECT_EQ(r[0].hi, 7.0);
}

TEST(IntervalBounds, ADecidedConditionTakesOneBranch) {
  const auto r = bounds("my_model(x[2], a[1]) {\nif x[1] > 0 then y = 1; else y = 2; endif;\nmy_model = y;\n}\n", {{1, 2}, {0, 0}});
  EXPECT_EQ(r[0].lo, 1.0);
  EXPECT_EQ(r[0].hi, 1.0);
}

TEST(IntervalBounds, ADivisorAwayFromZeroRaisesNothingAndOneNearZeroMay) {
  std::uint32_t may = 0;
  bounds(two_arg_model("x[1] / x[2]"), {{1, 2}, {1, 2}}, &may);
  EXPECT_EQ(may, 0u);
  bounds(two_arg_model("x[1] / x[2]"), {{1, 2}, {-1, 1}}, &may);
  EXPECT_EQ(may, 1u << static_cast<int>(ErrorKind::DivisionByZero));
}

TEST(IntervalBounds, SineReachesItsCrestOnlyWhereTheBoxHoldsOne) {
  const auto a = bounds(two_arg_model("sin(x[1])"), {{0, 1}, {0, 0}});
  EXPECT_LT(a[0].hi, 0.85);
  const auto b = bounds(two_arg_model("sin(x[1])"), {{1, 2}, {0, 0}});
  EXPECT_GE(b[0].hi, 1.0);
  EXPECT_GT(b[0].lo, 0.8);
}

TEST(IntervalBounds, AnRFunctionOfDecidedSignsKeepsTheSign) {
  // An intersection with a negative operand is negative: the steam's culling rests on this.
  const auto r = bounds(two_arg_model("x[1] & x[2]"), {{-2, -0.1}, {0, 1}});
  EXPECT_LT(r[0].hi, 0.0);
}

TEST(IntervalLibraryCalls, ALibraryCallIsBoundedThroughItsInclusionFunctionOrAssumedAnything) {
  // Whether the function has an inclusion function or the evaluator falls back to "any value,
  // any error", the property holds; transformations change x in place.
  check_contains("my_model(x[3], a[1]) {\narray c[3], xt[3];\nc = [0, 0.5, 0];\nxt = [x[1], x[2], x[3]];\nt = hfShift3D(xt, 0.2, 0, 0);\n"
                 "my_model = hfSphere(xt, c, 1) & hfA_Turbulence(x, 1.5);\n}\n",
                 300);
}

// Found by fuzz_interval (fuzz/regressions/fuzz_interval/folded_nan_constant): with huge
// parameters the constant folder makes an R-function of two overflowed values NaN; a NaN
// constant is the whole line to the interval evaluator, and the output saturates as a point's does.
TEST(IntervalBounds, AConstantFoldedToNaNBoundsWhatThePointEvaluatorGives) {
  CompileOptions opt;
  opt.params = {1e300, 1e300};
  check_contains("my_model(x[3], a[2]) {\nmy_model = (1e300 * ((a[2] & a[1]) & (a[1] & a[1]))) & (a[1] & a[1]);\n}\n", 20,
                 0, opt);
}

// Found by fuzz_interval (fuzz/regressions/fuzz_interval/noise_at_huge_coordinates): beyond 2^52
// a lattice cell's corner k + 1 equals k, and the noise's loop over the box's cells never ended.
TEST(IntervalLibraryCalls, NoiseOverABoxBeyondTwoToThe52IsItsDocumentedRange) {
  const std::string source =
      "my_model(x[3], a[1]) {\narray p[3];\np = [x[1], x[2], x[3]];\nmy_model = hfA_NoiseP(p);\n}\n";
  const auto r = bounds(source, {{1e16, 1e16 + 2}, {-1e17, -1e17}, {3e16, 3e16}});
  EXPECT_LE(r[0].lo, -1.0);
  EXPECT_GE(r[0].hi, 1.0);
}

// Found by fuzz_interval (fuzz/regressions/fuzz_interval/tan_of_an_overflowed_sum): tan of an
// argument that may be infinite may be NaN, which reaches the output as an overflow.
TEST(IntervalBounds, TanOfAnArgumentThatMayOverflowMayBeNaN) {
  check_contains(two_arg_model("tan(x[1] * 1e300 * 1e300)"), 50);
}

// Found by fuzz_interval (fuzz/regressions/fuzz_interval/step_limit_spent_by_some_points): each
// point counts its own loop steps, so a runaway loop that only some points of the box enter must
// not end, for the whole box, a later loop that the others still run.
TEST(IntervalControlFlow, AStepLimitReachedByOnlySomePointsLeavesTheRestUnknown) {
  CompileOptions opt;
  opt.max_steps = 100;
  opt.optimize = false;  // the optimizer drops the runaway loop, whose result is unused
  check_contains("my_model(x[2], a[1]) {\nt = 0;\ny = 0;\nif x[1] > 0 then\nwhile t < 16 loop t = t + 0; endloop;\nendif;\n"
                 "t = 0;\nwhile t < 1 loop y = x[2]; t = t + 1; endloop;\nmy_model = y;\n}\n",
                 100, 0, opt);
}

}  // namespace
}  // namespace hfvox::test
