// The HyperFun language as the original interpreter defines it: precedence, powers, the
// R-functions, conditions, arrays, loops, objects calling objects, built-in functions.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

namespace hfvox::test {
namespace {

double inter(double a, double b) { return a + b - std::sqrt(a * a + b * b); }
double uni(double a, double b) { return a + b + std::sqrt(a * a + b * b); }

// ---- precedence ----
TEST(Precedence, ProductsBindTighterThanSums) { EXPECT_DOUBLE_EQ(value("1 + 2 * 3 - 4 / 2"), 5.0); }

TEST(Precedence, SetOperationsBindLikeAdditionFromLeftToRight) {
  EXPECT_DOUBLE_EQ(value("1 + 2 & 3"), inter(3, 3));
  EXPECT_DOUBLE_EQ(value("1 & 2 + 3"), inter(1, 2) + 3);
  EXPECT_DOUBLE_EQ(value("2 * 2 | 1"), uni(4, 1));
}

TEST(Precedence, PowerIsLeftAssociative) { EXPECT_DOUBLE_EQ(value("2 ^ 3 ^ 2"), 64.0); }

TEST(Precedence, UnaryMinusBindsTighterThanPower) {
  EXPECT_DOUBLE_EQ(value("-2 ^ 2"), 4.0);
  EXPECT_DOUBLE_EQ(value("-x[1] ^ 3", {2, 0, 0}), -8.0);
}

TEST(Precedence, ParenthesesGroup) { EXPECT_DOUBLE_EQ(value("(1 + 2) * (3 - 1)"), 6.0); }

// ---- evaluation order ----
// The original runs postfix code that evaluates the last operand or argument first; the order
// shows when one of them changes an array in place (hfShift3D turns xt = (1.5, 0, 0) into
// (1, 0, 0), where the sphere of radius 1.2 is 1.44 - 1 = 0.44, against 1.44 - 2.25 first).
const char* kShiftedCopy = "array xt[3], c0[3];\nxt = [x[1], x[2], x[3]];\nc0 = [0, 0, 0];\n";

TEST(EvaluationOrder, TheRightOperandIsEvaluatedFirst) {
  const std::string m = model_with(std::string(kShiftedCopy) + "my_model = hfSphere(xt, c0, 1.2) + hfShift3D(xt, 0.5, 0, 0) * 0;");
  EXPECT_NEAR(run(m, {{1.5, 0, 0}})[0].values[0], 0.44, 1e-15);
  const std::string chain = model_with(std::string(kShiftedCopy) +
                                       "my_model = hfSphere(xt, c0, 1.2) - 1 + hfShift3D(xt, 0.5, 0, 0) * 0;");
  EXPECT_NEAR(run(chain, {{1.5, 0, 0}})[0].values[0], 0.44 - 1, 1e-15) << "along a chain of operators too";
}

TEST(EvaluationOrder, TheLastArgumentIsEvaluatedFirst) {
  const std::string builtin = model_with(std::string(kShiftedCopy) + "my_model = atan2(hfSphere(xt, c0, 1.2), hfShift3D(xt, 0.5, 0, 0));");
  EXPECT_NEAR(run(builtin, {{1.5, 0, 0}})[0].values[0], std::atan2(0.44, 1.0), 1e-15);
  // An array argument holds what the calls in the arguments to its right left in it.
  const std::string library = model_with(std::string(kShiftedCopy) + "my_model = hfSphere(xt, c0, 1 + hfShift3D(xt, 0.5, 0, 0) * 0.2);");
  EXPECT_NEAR(run(library, {{1.5, 0, 0}})[0].values[0], 0.44, 1e-15);
}

TEST(Precedence, TildeNegatesAndBackslashSubtractsSets) {
  EXPECT_DOUBLE_EQ(value("~x[1]", {2.5, 0, 0}), -2.5);
  EXPECT_DOUBLE_EQ(value("x[1] \\ x[2]", {1, 2, 0}), inter(1, -2));
  EXPECT_DOUBLE_EQ(value("x[1] @ x[2]", {1, 2, 0}), inter(1, 2));
}

// ---- powers, as the original computes them ----
TEST(Power, WholeExponentsOfNegativeBasesAreFine) {
  EXPECT_DOUBLE_EQ(value("x[1] ^ 3", {-2, 0, 0}), -8.0);
  EXPECT_DOUBLE_EQ(value("x[1] ^ x[2]", {-2, 3, 0}), -8.0);
  EXPECT_DOUBLE_EQ(value("x[1] ^ (-2)", {-2, 0, 0}), 0.25);
}

TEST(Power, AnExponentWithinEpsOfAWholeNumberCountsAsWhole) {
  Point p = at("x[1] ^ x[2]", {-2, 3.0000004, 0});
  EXPECT_EQ(p.errors, 0u);
  EXPECT_DOUBLE_EQ(p.values[0], -8.0);
}

TEST(Power, RealExponentOfANegativeBaseIsAnError) {
  Point p = at("x[1] ^ 0.5", {-4, 0, 0});
  EXPECT_TRUE(p.has(ErrorKind::PowDomain));
  EXPECT_TRUE(std::isfinite(p.values[0]));
}

TEST(Power, RealExponentIsExpOfExponentTimesLog) {
  EXPECT_NEAR(value("x[1] ^ 1.5", {4, 0, 0}), std::exp(1.5 * std::log(4.0)), 1e-15);
}

TEST(Power, BaseWithinEpsOfZeroGivesZero) {
  EXPECT_EQ(value("x[1] ^ 2", {1e-7, 0, 0}), 0.0);
  EXPECT_EQ(value("x[1] ^ x[2]", {1e-7, 2.5, 0}), 0.0);
}

TEST(Power, ZeroToAZeroOrNegativePowerIsAnError) {
  EXPECT_TRUE(at("x[1] ^ 0", {0, 0, 0}).has(ErrorKind::PowDomain));
  EXPECT_TRUE(at("x[1] ^ x[2]", {0, -1, 0}).has(ErrorKind::PowDomain));
  EXPECT_DOUBLE_EQ(value("x[1] ^ 0", {3, 0, 0}), 1.0);
}

// ---- R-functions ----
TEST(RFunctions, FollowTheAlphaZeroDefinitions) {
  EXPECT_DOUBLE_EQ(value("x[1] | x[2]", {1, -3, 0}), uni(1, -3));
  EXPECT_DOUBLE_EQ(value("x[1] & x[2]", {1, -3, 0}), inter(1, -3));
}

TEST(RFunctions, BothArgumentsZeroGiveZero) {
  EXPECT_EQ(value("x[1] | x[2]"), 0.0);
  EXPECT_EQ(value("x[1] & x[2]"), 0.0);
  EXPECT_EQ(value("x[1] \\ x[2]"), 0.0);
}

TEST(RFunctions, HugeMagnitudesDoNotOverflow) {
  Point p = at("x[1] | x[2]", {1e200, 1e200, 0});
  EXPECT_EQ(p.errors, 0u);
  EXPECT_NEAR(p.values[0] / 1e200, 2 + std::sqrt(2.0), 1e-14);
}

TEST(RFunctions, TinyMagnitudesDoNotUnderflow) {
  // The plain sqrt(a² + b²) would give sqrt(0) = 0 and so 2e-200.
  EXPECT_NEAR(value("x[1] & x[2]", {1e-200, 1e-200, 0}) / 1e-200, 2 - std::sqrt(2.0), 1e-14);
}

TEST(RFunctions, UnionIsPositiveWhereEitherArgumentIs) {
  EXPECT_GT(value("x[1] | x[2]", {0.5, -2, 0}), 0.0);
  EXPECT_LT(value("x[1] & x[2]", {0.5, -2, 0}), 0.0);
}

// ---- conditions ----
std::string cond_model(const std::string& cond) {
  return model_with("if " + cond + " then y = 1; else y = 0; endif;\nmy_model = y;");
}
double cond(const std::string& c, std::array<double, 3> x = {0, 0, 0}) {
  return run(cond_model(c), {{x[0], x[1], x[2]}})[0].values[0];
}

TEST(Conditions, RelationsCompare) {
  EXPECT_EQ(cond("x[1] < 1", {0.5, 0, 0}), 1.0);
  EXPECT_EQ(cond("x[1] > 1", {0.5, 0, 0}), 0.0);
  EXPECT_EQ(cond("x[1] <= 0.5", {0.5, 0, 0}), 1.0);
  EXPECT_EQ(cond("x[1] >= 0.6", {0.5, 0, 0}), 0.0);
  EXPECT_EQ(cond("x[1] /= 0.5", {0.5, 0, 0}), 0.0);
}

TEST(Conditions, EqualityHoldsWithinEps) {
  EXPECT_EQ(cond("x[1] = 1", {1 + 5e-7, 0, 0}), 1.0);
  EXPECT_EQ(cond("x[1] = 1", {1 + 2e-6, 0, 0}), 0.0);
}

TEST(Conditions, AndAndOrHaveOnePrecedenceFromLeftToRight) {
  // (1 or 1) and 0, not 1 or (1 and 0)
  EXPECT_EQ(cond("x[1] = 0 or x[1] = 0 and x[1] = 1"), 0.0);
}

TEST(Conditions, NotAppliesToTheOperandBeforeARelation) {
  // (not 0) < 2 is true, not (0 < 2) would be false
  EXPECT_EQ(cond("not x[1] < 2"), 1.0);
}

TEST(Conditions, SetOperatorsStaySetTheoreticInsideConditions) {
  EXPECT_EQ(cond("x[1] | x[2] > 0", {-1, -1, 0}), 0.0);  // union(-1,-1) < 0
  EXPECT_EQ(cond("x[1] & x[2] > 0", {1, 1, 0}), 1.0);
}

TEST(Conditions, ParenthesesMayHoldConditions) {
  EXPECT_EQ(cond("(x[1] > 0) and (x[2] > 0)", {1, 1, 0}), 1.0);
  EXPECT_EQ(cond("(x[1] > 0) and (x[2] > 0)", {1, -1, 0}), 0.0);
  EXPECT_EQ(cond("(x[1] + 1) * 2 > 3", {1, 0, 0}), 1.0);
}

TEST(Conditions, ANumberIsTrueWhenItsMagnitudeReachesEps) {
  EXPECT_EQ(cond("x[1]", {2e-6, 0, 0}), 1.0);
  EXPECT_EQ(cond("x[1]", {5e-7, 0, 0}), 0.0);
}

TEST(Conditions, ElseIsOptionalAndIfsNest) {
  std::string m = model_with(
      "y = 0;\n"
      "if x[1] > 0 then\n  if x[2] > 0 then y = 1; else y = 2; endif;\nelse y = 3; endif;\n"
      "if x[3] > 0 then y = y + 10; endif;\n"
      "my_model = y;");
  auto r = run(m, {{1, 1, 0}, {1, -1, 1}, {-1, 0, 0}});
  EXPECT_EQ(r[0].values[0], 1.0);
  EXPECT_EQ(r[1].values[0], 12.0);
  EXPECT_EQ(r[2].values[0], 3.0);
}

// ---- loops ----
TEST(Loops, WhileRepeatsUntilTheConditionFails) {
  std::string m = model_with("i = 1; sum = 0;\nwhile i <= 10 loop sum = sum + i; i = i + 1; endloop;\nmy_model = sum;");
  EXPECT_EQ(run(m, {{0, 0, 0}})[0].values[0], 55.0);
}

TEST(Loops, EachPointOfABatchRunsItsOwnNumberOfIterations) {
  std::string m = model_with("n = 0;\nwhile n < x[1] loop n = n + 1; endloop;\nmy_model = n * 10 + x[1];");
  auto r = run(m, {{3, 0, 0}, {0, 0, 0}, {7, 0, 0}, {1, 0, 0}});
  EXPECT_EQ(r[0].values[0], 33.0);
  EXPECT_EQ(r[1].values[0], 0.0);
  EXPECT_EQ(r[2].values[0], 77.0);
  EXPECT_EQ(r[3].values[0], 11.0);
}

TEST(Loops, LoopsNestAndUpdateArrays) {
  std::string m = model_with(
      "array v[4];\nv = [0, 0, 0, 0];\ni = 1;\n"
      "while i <= 4 loop\n  j = 1;\n  while j <= i loop v[i] = v[i] + j; j = j + 1; endloop;\n  i = i + 1;\nendloop;\n"
      "my_model = v[1] + 10 * v[2] + 100 * v[3] + 1000 * v[4];");
  EXPECT_EQ(run(m, {{0, 0, 0}})[0].values[0], 1 + 10 * 3 + 100 * 6 + 1000 * 10.0);
}

TEST(Loops, ARunawayLoopStopsAtTheStepLimit) {
  CompileOptions opt;
  opt.max_steps = 1000;
  auto r = run(model_with("i = 0;\nwhile 1 loop i = i + 1; endloop;\nmy_model = i;"), {{0, 0, 0}}, opt);
  EXPECT_TRUE(r[0].has(ErrorKind::StepLimit));
  EXPECT_EQ(r[0].values[0], 1000.0);
}

// ---- arrays ----
TEST(Arrays, IndicesStartAtOne) {
  std::string m = model_with("array v[3];\nv = [10, 20, 30];\nmy_model = v[1] + v[3] / 10;");
  EXPECT_EQ(run(m, {{0, 0, 0}})[0].values[0], 13.0);
}

TEST(Arrays, ElementsCanBeAssignedOneByOne) {
  std::string m = model_with("array v[2];\nv[1] = x[1]; v[2] = x[2] * 2;\nmy_model = v[1] - v[2];");
  EXPECT_EQ(run(m, {{5, 1, 0}})[0].values[0], 3.0);
}

TEST(Arrays, RunTimeIndicesAreRoundedAsTheOriginalRoundsThem) {
  std::string m = model_with("array v[3];\nv = [10, 20, 30];\nmy_model = v[x[1]];");
  auto r = run(m, {{1.5, 0, 0}, {2.49, 0, 0}, {0.6, 0, 0}, {3, 0, 0}});
  EXPECT_EQ(r[0].values[0], 20.0);  // 1.5 rounds up
  EXPECT_EQ(r[1].values[0], 20.0);
  EXPECT_EQ(r[2].values[0], 10.0);
  EXPECT_EQ(r[3].values[0], 30.0);
}

TEST(Arrays, RunTimeIndicesOutOfRangeAreErrorsPerPoint) {
  std::string m = model_with("array v[3];\nv = [10, 20, 30];\nv[x[2]] = 5;\nmy_model = v[x[1]];");
  auto r = run(m, {{4, 1, 0}, {1, 1, 0}, {2, 0, 0}});
  EXPECT_TRUE(r[0].has(ErrorKind::IndexRange));
  EXPECT_EQ(r[1].errors, 0u);
  EXPECT_EQ(r[1].values[0], 5.0);
  EXPECT_TRUE(r[2].has(ErrorKind::IndexRange));  // the store to v[0]
}

TEST(Arrays, AttributesAreOutputsInOrder) {
  CompileOptions opt;
  opt.outputs.s = {2, 1};
  auto r = run(model_with("s[1] = x[1]; s = [s[1], x[2]];\nmy_model = 1;"), {{3, 4, 0}}, opt);
  EXPECT_EQ(r[0].values, (std::vector<double>{1, 4, 3}));
}

TEST(Arrays, ParametersComeFromTheOptions) {
  CompileOptions opt;
  opt.params = {2, 5};
  EXPECT_EQ(run(model_with("my_model = a[1] * x[1] + a[2];"), {{3, 0, 0}}, opt)[0].values[0], 11.0);
}

// ---- objects ----
const char* kTwoObjects =
    "-- a ball and a slab, and their union\n"
    "ball(x[3], a[1]) { ball = 1 - x[1]^2 - x[2]^2 - x[3]^2; }\n"
    "slab(x[3], a[1]) { slab = 0.5 - abs(x[3]); }\n"
    "my_model(x[3], a[1]) { my_model = ball(x, a) | slab(x, a); }\n";

TEST(Objects, AnObjectMayCallTheOthersOfItsFile) {
  double x = 0.3, y = 0.2, z = 0.9;
  double b = 1 - x * x - y * y - z * z, s = 0.5 - z;
  EXPECT_NEAR(run(kTwoObjects, {{x, y, z}})[0].values[0], uni(b, s), 1e-15);
}

TEST(Objects, ObjectOptionPicksOne) {
  CompileOptions opt;
  opt.object = "SLAB";
  EXPECT_DOUBLE_EQ(run(kTwoObjects, {{0, 0, 0.25}}, opt)[0].values[0], 0.25);
}

TEST(Objects, ACalleeSArrayComesBackToTheCaller) {
  const char* src =
      "paint(x[3], a[1], s[2]) { s[1] = x[1]; s[2] = 7; paint = 1; }\n"
      "my_model(x[3], a[1], s[2]) { f = paint(x, a, s); my_model = f + s[1] + s[2]; }\n";
  EXPECT_EQ(run(src, {{2, 0, 0}})[0].values[0], 10.0);
}

TEST(Objects, ACalleeGivenOnlyXAndAWorksOnTheCallersSAndCopiesItBack) {
  // paint's s[1] is the caller's s[1] (3), which it turns into 3 * 10 + x[1]; s[2] stays.
  const char* src =
      "paint(x[3], a[1], s[1]) { s[1] = s[1] * 10 + x[1]; paint = 1; }\n"
      "my_model(x[3], a[1], s[2]) { s[1] = 3; s[2] = 5; f = paint(x, a); my_model = f; }\n";
  CompileOptions opt;
  opt.outputs.s = {1, 2};
  EXPECT_EQ(run(src, {{2, 0, 0}}, opt)[0].values, (std::vector<double>{1, 32, 5}));
}

TEST(Objects, NamesAreCaseInsensitiveAndCommentsAreIgnored) {
  const char* src = "My_Model(X[3], A[1]) { -- comment\n  Y = X[1] * 2; -- another\n  MY_MODEL = y + SQRT(4); }";
  EXPECT_EQ(run(src, {{1, 0, 0}})[0].values[0], 4.0);
}

// ---- built-in functions ----
TEST(Builtins, MatchTheMathLibrary) {
  const double v = 0.37;
  std::array<double, 3> x = {v, 0, 0};
  EXPECT_NEAR(value("sqrt(x[1])", x), std::sqrt(v), 1e-15);
  EXPECT_NEAR(value("exp(x[1])", x), std::exp(v), 1e-15);
  EXPECT_NEAR(value("log(x[1])", x), std::log(v), 1e-15);
  EXPECT_NEAR(value("logd(x[1])", x), std::log10(v), 1e-15);
  EXPECT_NEAR(value("sin(x[1])", x), std::sin(v), 1e-15);
  EXPECT_NEAR(value("cos(x[1])", x), std::cos(v), 1e-15);
  EXPECT_NEAR(value("tan(x[1])", x), std::tan(v), 1e-15);
  EXPECT_NEAR(value("asin(x[1])", x), std::asin(v), 1e-15);
  EXPECT_NEAR(value("acos(x[1])", x), std::acos(v), 1e-15);
  EXPECT_NEAR(value("atan(x[1])", x), std::atan(v), 1e-15);
  EXPECT_NEAR(value("atan2(x[1], 2)", x), std::atan2(v, 2.0), 1e-15);
  EXPECT_NEAR(value("sinh(x[1])", x), std::sinh(v), 1e-15);
  EXPECT_NEAR(value("cosh(x[1])", x), std::cosh(v), 1e-15);
  EXPECT_NEAR(value("tanh(x[1])", x), std::tanh(v), 1e-15);
}

TEST(Builtins, VectorMathStaysWithinOneBillionthOfLibm) {
  struct Fn {
    const char* name;
    double (*ref)(double);
    double lo, hi;
  } fns[] = {
      {"exp", [](double v) { return std::exp(v); }, -700, 700},
      {"log", [](double v) { return std::log(v); }, 1e-300, 1e300},
      {"logd", [](double v) { return std::log10(v); }, 1e-300, 1e300},
      {"sin", [](double v) { return std::sin(v); }, -1e4, 1e4},
      {"cos", [](double v) { return std::cos(v); }, -1e4, 1e4},
      {"tan", [](double v) { return std::tan(v); }, -1.5, 1.5},
      {"asin", [](double v) { return std::asin(v); }, -1, 1},
      {"acos", [](double v) { return std::acos(v); }, -1, 1},
      {"atan", [](double v) { return std::atan(v); }, -1e6, 1e6},
      {"sinh", [](double v) { return std::sinh(v); }, -700, 700},
      {"cosh", [](double v) { return std::cosh(v); }, -700, 700},
      {"tanh", [](double v) { return std::tanh(v); }, -30, 30},
      {"sqrt", [](double v) { return std::sqrt(v); }, 0, 1e300},
  };
  for (const Fn& f : fns) {
    std::vector<std::vector<double>> pts;
    const bool logscale = f.lo > 0 && f.hi / f.lo > 1e6;
    for (int i = 0; i <= 400; ++i) {
      double t = i / 400.0;
      pts.push_back({logscale ? f.lo * std::pow(f.hi / f.lo, t) : f.lo + (f.hi - f.lo) * t, 0, 0});
    }
    auto r = run(model_with(std::string("my_model = ") + f.name + "(x[1]);"), pts);
    for (size_t i = 0; i < pts.size(); ++i) {
      double want = f.ref(pts[i][0]);
      EXPECT_NEAR(r[i].values[0], want, 1e-9 * std::fabs(want) + 1e-300) << f.name << "(" << pts[i][0] << ")";
    }
  }
  for (double y = -3; y <= 3; y += 0.37)
    EXPECT_NEAR(value("atan2(x[1], x[2])", {y, 0.7, 0}), std::atan2(y, 0.7), 1e-15);
}

TEST(Builtins, RoundingAndPartsOfNumbers) {
  EXPECT_EQ(value("abs(x[1])", {-2.5, 0, 0}), 2.5);
  EXPECT_EQ(value("ceil(x[1])", {-2.5, 0, 0}), -2.0);
  EXPECT_EQ(value("floor(x[1])", {-2.5, 0, 0}), -3.0);
  EXPECT_EQ(value("int(x[1])", {-2.75, 0, 0}), -2.0);
  EXPECT_EQ(value("frac(x[1])", {-2.75, 0, 0}), -0.75);
  EXPECT_EQ(value("max(x[1], 3)", {-2.5, 0, 0}), 3.0);
  EXPECT_EQ(value("min(x[1], 3)", {-2.5, 0, 0}), -2.5);
  EXPECT_EQ(value("sign(x[1])", {-2.5, 0, 0}), -1.0);
  EXPECT_EQ(value("sign(x[1])", {0, 0, 0}), 1.0);
}

TEST(Builtins, ModRoundsItsArgumentsFirst) {
  EXPECT_EQ(value("mod(x[1], x[2])", {7.4, 2.6, 0}), 1.0);   // fmod(7, 3)
  EXPECT_EQ(value("mod(x[1], x[2])", {-7, 3, 0}), -1.0);
}

}  // namespace
}  // namespace hfvox::test
