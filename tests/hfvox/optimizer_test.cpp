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

}  // namespace
}  // namespace hfvox::test
