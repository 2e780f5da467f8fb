// Constant folding, common-subexpression and dead-code elimination, seen through TapeStats.
#include <gtest/gtest.h>

#include "test_util.h"

namespace hfvox::test {
namespace {

int instructions(const std::string& src, std::vector<int> s, bool f = true, bool optimize = true,
                 std::vector<double> params = {}) {
  CompileOptions opt;
  opt.outputs.f = f;
  opt.outputs.s = std::move(s);
  opt.optimize = optimize;
  opt.params = std::move(params);
  return Model::compile(src, "opt.hf", opt).stats().instructions;
}

const char* kRepeated =
    "my_model(x[3], a[1], s[3]) {\n"
    "  s[1] = sqrt(x[1]*x[1] + x[2]*x[2]) - 1;\n"
    "  s[2] = sqrt(x[1]*x[1] + x[2]*x[2]) - 1;\n"
    "  s[3] = exp(x[3]) * cos(x[1]) + sin(x[2]) / 3;\n"
    "  my_model = 1;\n"
    "}\n";

TEST(Optimizer, EqualExpressionsAreComputedOnce) {
  int one = instructions(kRepeated, {1}, false);
  EXPECT_EQ(instructions(kRepeated, {1, 2}, false), one);
  EXPECT_GT(instructions(kRepeated, {1, 2}, false, false), one);
}

TEST(Optimizer, OutputsNotAskedForAreNotComputed) {
  int s1 = instructions(kRepeated, {1}, false);
  int s3 = instructions(kRepeated, {3}, false);
  int all = instructions(kRepeated, {1, 2, 3}, false);
  EXPECT_EQ(all, s1 + s3);
  EXPECT_EQ(instructions(kRepeated, {}, true), 0);  // f = 1 is a constant
}

TEST(Optimizer, ParameterArithmeticIsFolded) {
  const char* src = "my_model(x[3], a[2]) { k = a[1] * 2 + a[2] ^ 2; my_model = x[1] + k; }";
  EXPECT_EQ(instructions(src, {}, true, true, {5, 3}), 1);  // one addition
  EXPECT_EQ(run(src, {{1, 0, 0}}, [] { CompileOptions o; o.params = {5, 3}; return o; }())[0].values[0], 20.0);
}

TEST(Optimizer, ArrayLiteralsAndConstantIndicesAreFolded) {
  const char* src = "my_model(x[3], a[1]) { array v[3]; v = [1, 2, 3]; my_model = x[1] * (v[1] + v[3]); }";
  EXPECT_EQ(instructions(src, {}), 1);
}

TEST(Optimizer, ABranchNoValueDependsOnDisappears) {
  const char* src = "my_model(x[3], a[1]) { if x[1] > 0 then t = sqrt(x[1]); else t = 0; endif; my_model = x[2]; }";
  EXPECT_EQ(instructions(src, {}), 0);
}

TEST(Optimizer, ALoopNoOutputNeedsDisappears) {
  const char* src = "my_model(x[3], a[1]) { i = 0; while i < 10 loop i = i + 1; endloop; my_model = x[2] * 2; }";
  EXPECT_EQ(instructions(src, {}), 1);
}

TEST(Optimizer, UnoptimizedAndOptimizedTapesAgree) {
  CompileOptions plain;
  plain.optimize = false;
  plain.outputs.s = {1, 2, 3};
  CompileOptions opt = plain;
  opt.optimize = true;
  std::vector<std::vector<double>> pts = {{0.3, -0.7, 1.1}, {2, 1, -0.5}};
  auto a = run(kRepeated, pts, plain), b = run(kRepeated, pts, opt);
  for (size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(a[i].values, b[i].values);
}

// Control points built in a loop, as the gallery's candle and explosion build them: the loop
// reads nothing of the point.
const char* kControlPointLoop =
    "my_model(x[3], a[1]) {\n"
    "  array v[12];\n"
    "  i = 0;\n"
    "  while (i < 4) loop\n"
    "    t = i / 3;\n"
    "    r = 0;\n"
    "    if (t > 0.3) then r = 0.9 * (t - 0.3) * (t - 0.3) * 4; endif;\n"
    "    v[3 * i + 1] = r * sin(11 * t) + 0.4 * t;\n"
    "    v[3 * i + 2] = -5 + 11 * t;\n"
    "    v[3 * i + 3] = r * cos(11 * t);\n"
    "    i = i + 1;\n"
    "  endloop;\n"
    "  my_model = x[1] * v[4] + x[2] * v[8] + x[3] * v[12] + i;\n"
    "}\n";

TEST(Optimizer, ALoopThatReadsNothingOfThePointRunsAtCompileTime) {
  // What is left is the sum of three products: no loop, no stores at a run-time index.
  EXPECT_EQ(instructions(kControlPointLoop, {}), 6);
  EXPECT_GT(instructions(kControlPointLoop, {}, true, false), 100);
  CompileOptions plain;
  plain.optimize = false;
  const std::vector<std::vector<double>> pts = {{0.3, -0.7, 1.1}, {2, 1, -0.5}, {0, 0, 0}};
  const auto folded = run(kControlPointLoop, pts), looped = run(kControlPointLoop, pts, plain);
  for (size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(folded[i].values, looped[i].values) << "point " << i;
}

TEST(Optimizer, ALoopThatReadsThePointStaysALoop) {
  const char* src = "my_model(x[3], a[1]) { i = 0; y = 0; while i < 3 loop y = y + x[1]; i = i + 1; endloop; my_model = y; }";
  EXPECT_GT(instructions(src, {}), 3);
  EXPECT_EQ(run(src, {{2, 0, 0}})[0].values[0], 6.0);
}

TEST(Optimizer, AConstantLoopUnderAConditionOnThePointStaysALoop) {
  // Only the points that take the branch run it (and spend its steps): it cannot be run once
  // for all of them.
  const char* src = "my_model(x[3], a[1]) { y = 1; if x[1] > 0 then i = 0; while i < 3 loop y = y * 2; i = i + 1; "
                    "endloop; endif; my_model = y; }";
  EXPECT_GT(instructions(src, {}), 3);
  const auto r = run(src, {{1, 0, 0}, {-1, 0, 0}});
  EXPECT_EQ(r[0].values[0], 8.0);
  EXPECT_EQ(r[1].values[0], 1.0);
}

TEST(Optimizer, StepsALoopTookAtCompileTimeCountAgainstEveryPointsStepLimit) {
  // 60 steps at compile time, then 50 at the point: past a limit of 100, within one of 110.
  const char* src = "my_model(x[3], a[1]) { i = 0; while i < 60 loop i = i + 1; endloop; j = 0; "
                    "while j < 50 + 0 * x[1] loop j = j + 1; endloop; my_model = i + j; }";
  for (bool optimize : {true, false}) {
    CompileOptions o;
    o.optimize = optimize;
    o.max_steps = 100;
    EXPECT_TRUE(run(src, {{0, 0, 0}}, o)[0].has(ErrorKind::StepLimit)) << "optimize " << optimize;
    o.max_steps = 110;
    const Point p = run(src, {{0, 0, 0}}, o)[0];
    EXPECT_FALSE(p.has(ErrorKind::StepLimit)) << "optimize " << optimize;
    EXPECT_EQ(p.values[0], 110.0);
  }
}

TEST(Optimizer, AConstantLoopPastTheStepLimitIsLeftToRunTimeAndRaisesThere) {
  // A loop that never ends compiles at once and stops at the limit at every point.
  const char* src = "my_model(x[3], a[1]) { i = 0; while 1 loop i = i + 1; endloop; my_model = x[1] + i; }";
  CompileOptions o;
  o.max_steps = 1000;
  EXPECT_TRUE(run(src, {{0, 0, 0}}, o)[0].has(ErrorKind::StepLimit));
}

TEST(Optimizer, AnIndexOutOfRangeInAConstantLoopIsARunTimeErrorAsWithoutFolding) {
  const char* src = "my_model(x[3], a[1]) { array v[2]; i = 0; while i < 3 loop i = i + 1; v[i] = i; endloop; "
                    "my_model = x[1] + v[2]; }";
  EXPECT_EQ(compile_error(src), "");
  EXPECT_TRUE(run(src, {{0, 0, 0}})[0].has(ErrorKind::IndexRange));
}

TEST(Optimizer, AScalarFirstAssignedInALoopThatNeverRunsIsZeroAfterIt) {
  const char* src = "my_model(x[3], a[1]) { while 0 loop k = 5; endloop; my_model = x[1] + k; }";
  EXPECT_EQ(run(src, {{2, 0, 0}})[0].values[0], 2.0);
}

TEST(Optimizer, ALoopAbandonedAtCompileTimeGivesTheValuesAndErrorsOfTheSameLoopAtRunTime) {
  // Found by fuzz_evaluate. Run at compile time, the loop's first iteration compiles the
  // library call in the condition (an instruction for run time), then finds u[0] out of range
  // inside the else branch, whose scope is still open when the attempt is dropped. The loop
  // compiled after must not reuse the dropped attempt's instructions.
  const char* src =
      "my_model(x[3], a[2], s[2]) {\n"
      "  array u[3], w[4];\n"
      "  t1 = 0; t2 = 0; t3 = 0;\n"
      "  u = [0, 0, 0];\n"
      "  w = [0, 0, 0, 0.5];\n"
      "  t1 = w[4];\n"
      "  while (t2 < 14) loop\n"
      "    if (hfdint(sinh(t2), (t1 | w[3]), (~a[1]), (a[1] ^ a[1])) = ((t2 ^ a[1]) ^ (a[1] / (-1.5)))) then\n"
      "      t2 = (((w[1] - 0.5) + hfa_pulse((-1542.015625), 0, 0)) + x[1]);\n"
      "      t1 = (cosh((-9252.996643066406)) & t1);\n"
      "    else\n"
      "      s[2] = min((cosh(1e+20) \\ t3), atan2(a[1], 17103.999298095703));\n"
      "      u[(-t1 + 0.5)] = x[2];\n"
      "    endif;\n"
      "    t2 = t2 + 1;\n"
      "  endloop;\n"
      "  my_model = x[1] + t1 + t2;\n"
      "}\n";
  // The same loop kept for run time by an end that depends on the point (dead code, such as
  // the store into u, is dropped as in any optimized tape, with its errors).
  std::string kept = src;
  kept.replace(kept.find("t2 < 14"), 7, "t2 < 14 + 0 * x[3]");
  const std::vector<std::vector<double>> pts = {{2, 0.5, 0}, {-1, 3, 0}, {20, 1, 1}};
  const auto folded = run(src, pts), looped = run(kept, pts);
  for (size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(folded[i].values, looped[i].values) << "point " << i;
    EXPECT_EQ(folded[i].errors, looped[i].errors) << "point " << i;
  }
}

}  // namespace
}  // namespace hfvox::test
