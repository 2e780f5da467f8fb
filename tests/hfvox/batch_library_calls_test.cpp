// The evaluator calls hfConvCurve and hfA_Turbulence once per batch (their batch entry points):
// each point still gets the value and the errors the per-point call gives it, also where only
// some points of a batch take the branch holding the call, and whatever the batch it is in.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "lib/library.h"
#include "lib/noise.h"
#include "test_util.h"

namespace hfvox::test {
namespace {

// The per-point entry point of a library function at x, the other arguments as given.
double per_point(const char* name, std::vector<double> x, const std::vector<std::vector<double>>& rest,
                 bool* raised = nullptr) {
  static const lib::NoiseTables noise;  // the default seed, as the models below use
  const lib::Function* f = lib::find_function(name);
  std::vector<std::vector<double>> values = {std::move(x)};
  values.insert(values.end(), rest.begin(), rest.end());
  std::vector<lib::ArrayRef> refs;
  for (auto& v : values) refs.push_back({v.data(), static_cast<int>(v.size())});
  lib::CallContext ctx(&noise);
  const double r = f->fn(refs.data(), static_cast<int>(refs.size()), ctx);
  if (raised) *raised = ctx.raised();
  return r;
}

std::vector<std::vector<double>> random_points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-8, 10);
  std::vector<std::vector<double>> p(n);
  for (auto& q : p) q = {u(rng), u(rng), u(rng)};
  return p;
}

bool close(double a, double b) { return std::fabs(a - b) <= 1e-13 * std::fmax(std::fabs(a), std::fabs(b)); }

const std::vector<double> kVertices = {0, -6, 0, 0, -5, 0, 0, -4, 0, 0, -2, 0, 0, 0, 0,
                                       0, 2,  0, 0, 4,  0, 0, 6,  0, 0, 8,  0, 0, 10, 0};

TEST(BatchLibraryCalls, ACallInsideABranchGivesEachPointItsPerPointValue) {
  const std::string src = model_with(
      "array v[30], w[9];\n"
      "v = [0, -6, 0, 0, -5, 0, 0, -4, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 0, 4, 0, 0, 6, 0, 0, 8, 0, 0, 10, 0];\n"
      "w = [1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5];\n"
      "if x[1] > 0 then r = hfConvCurve(x, v, w, 0.1); else r = hfA_Turbulence(x, 1.5) + 7; endif;\n"
      "my_model = r;");
  const auto pts = random_points(700, 3);
  const auto res = run(src, pts);
  const std::vector<double> S(9, 1.5);
  for (size_t i = 0; i < pts.size(); ++i) {
    const double want = pts[i][0] > 0 ? per_point("hfconvcurve", pts[i], {kVertices, S, {0.1}})
                                      : per_point("hfa_turbulence", pts[i], {{1.5}}) + 7;
    ASSERT_TRUE(close(res[i].values[0], want)) << i << ": " << res[i].values[0] << " vs " << want;
    ASSERT_EQ(res[i].errors, 0u) << i;
  }
}

TEST(BatchLibraryCalls, ErrorsOfABatchCallGoOnlyToThePointsThatMadeTheCall) {
  // A zero-length segment is a model error, raised only where the branch runs the call.
  const std::string src = model_with(
      "array v[9], w[2];\n"
      "v = [0, 0, 0, 1, 0, 0, 1, 0, 0];\n"
      "w = [1.5, 1.5];\n"
      "r = 0;\n"
      "if x[2] < 0 then r = hfConvCurve(x, v, w, 0.1); endif;\n"
      "my_model = r;");
  const auto pts = random_points(300, 4);
  const auto res = run(src, pts);
  for (size_t i = 0; i < pts.size(); ++i) {
    bool raised = false;
    const double want = pts[i][1] < 0 ? per_point("hfconvcurve", pts[i], {{0, 0, 0, 1, 0, 0, 1, 0, 0}, {1.5, 1.5}, {0.1}}, &raised) : 0.0;
    ASSERT_TRUE(close(res[i].values[0], want)) << i;
    EXPECT_EQ(res[i].has(ErrorKind::Model), pts[i][1] < 0) << i;
    EXPECT_EQ(raised, pts[i][1] < 0) << i;
  }
}

TEST(BatchLibraryCalls, ASkeletonThatDependsOnThePointGivesThePerPointValues) {
  // vertex[2] follows x[3]: no constant skeleton, each point through the per-point form.
  const std::string src = model_with(
      "array v[9], w[2];\n"
      "w = [1.5, 0.5];\n"
      "v[1] = 0; v[2] = x[3]; v[3] = 0; v[4] = 1; v[5] = 2; v[6] = 0; v[7] = 1; v[8] = 4; v[9] = 1;\n"
      "my_model = hfConvCurve(x, v, w, 0.1) + hfA_Turbulence(x, x[1] + 9);");
  const auto pts = random_points(300, 5);
  const auto res = run(src, pts);
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    const double want = per_point("hfconvcurve", p, {{0, p[2], 0, 1, 2, 0, 1, 4, 1}, {1.5, 0.5}, {0.1}}) +
                        per_point("hfa_turbulence", p, {{p[0] + 9}});
    ASSERT_TRUE(close(res[i].values[0], want)) << i;
  }
}

TEST(BatchLibraryCalls, SteamValuesDoNotDependOnTheBatchAPointIsIn) {
  std::ifstream in(HFVOX_MODELS_DIR "/steam.hf");
  std::stringstream ss;
  ss << in.rdbuf();
  const auto pts = random_points(531, 6);
  const auto all = run(ss.str(), pts);
  for (size_t i = 0; i < pts.size(); i += 37) {
    const auto one = run(ss.str(), {pts[i]});
    EXPECT_EQ(one[0].values, all[i].values) << i;
  }
}

}  // namespace
}  // namespace hfvox::test
