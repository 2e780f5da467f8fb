// A point's results never depend on the batch it is evaluated in, nor on the thread.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <thread>

#include "test_util.h"

namespace hfvox::test {
namespace {

// Branches, loops, run-time indices, transcendental functions and errors.
const char* kDivergent =
    "my_model(x[3], a[1], s[2]) {\n"
    "  array v[4];\n"
    "  v = [1.5, -2, 3, 0.25];\n"
    "  n = 0; acc = 0;\n"
    "  while n < abs(x[1]) * 3 loop acc = acc + sin(n * x[2]); n = n + 1; endloop;\n"
    "  if x[2] > 0 then\n"
    "    k = v[1 + mod(abs(x[3]) * 10, 4)];\n"
    "    if x[3] < 0.5 then s[1] = log(x[2]) * k; else s[1] = exp(-x[2]); endif;\n"
    "  else\n"
    "    s[1] = sqrt(x[1]) + atan2(x[2], x[3]);\n"
    "  endif;\n"
    "  s[2] = (x[1] | x[2]) & (x[3] \\ acc) ^ 2;\n"
    "  my_model = acc + s[1] / (x[3] - 0.25);\n"
    "}\n";

struct Batch {
  std::vector<double> coords, out;
  std::vector<std::uint32_t> err;
};

std::vector<std::array<double, 3>> random_points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-2, 2);
  std::vector<std::array<double, 3>> p(n);
  for (auto& q : p) q = {u(rng), u(rng), u(rng)};
  p[0][2] = 0.25;  // a division by zero
  return p;
}

void evaluate(Evaluator& ev, int outs, const std::vector<std::array<double, 3>>& pts, Batch& b) {
  const int n = static_cast<int>(pts.size());
  b.coords.assign(3 * static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) b.coords[static_cast<size_t>(d) * n + i] = pts[i][d];
  b.out.assign(static_cast<size_t>(outs) * n, 0);
  b.err.assign(n, 0);
  ev.evaluate(b.coords.data(), n, b.out.data(), b.err.data());
}

Model divergent_model() {
  CompileOptions opt;
  opt.outputs.s = {1, 2};
  return Model::compile(kDivergent, "divergent.hf", opt);
}

TEST(Batches, EveryPointGetsTheSameResultAloneAsInAnyBatch) {
  Model m = divergent_model();
  auto ev = m.make_evaluator();
  const int outs = m.output_count();
  auto pts = random_points(1000, 7);
  Batch all;
  evaluate(*ev, outs, pts, all);
  int errors = 0;
  for (int i = 0; i < 1000; ++i) {
    Batch one;
    evaluate(*ev, outs, {pts[i]}, one);
    errors += one.err[0] != 0;
    ASSERT_EQ(one.err[0], all.err[i]) << i;
    for (int o = 0; o < outs; ++o)
      ASSERT_EQ(std::memcmp(&one.out[o], &all.out[static_cast<size_t>(o) * 1000 + i], sizeof(double)), 0)
          << "point " << i << " output " << o;
  }
  EXPECT_GT(errors, 0);  // the test covers error lanes too
  EXPECT_LT(errors, 1000);
}

TEST(Batches, ASineCosineAndTangentDoNotDependOnAHugeArgumentBesideItInTheBatch) {
  // SLEEF reduces both lanes of a pair the same way, its slowest way when one is huge, which
  // changed the other's last bits (found by fuzz_evaluate: sin of 1.1e12 beside 1e300).
  const std::string src = model_with("my_model = sin(x[1]) + 2 * cos(x[1]) + 4 * tan(x[1]);");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> exponent(-3, 20), unit(0, 1);
  auto any = [&] { return std::pow(10.0, exponent(rng)) * (unit(rng) < 0.5 ? -1 : 1); };
  std::vector<std::vector<double>> batch;
  for (int i = 0; i < 2000; ++i) batch.push_back({any(), 0, 0});
  for (double huge : {1e15, 1e300}) batch.insert(batch.begin() + 1, {huge, 0, 0});  // beside the first points
  const auto together = run(src, batch);
  for (size_t i = 0; i < batch.size(); ++i) {
    const Point alone = run(src, {batch[i]})[0];
    ASSERT_EQ(alone.values, together[i].values) << "x = " << batch[i][0];
    ASSERT_EQ(alone.errors, together[i].errors) << "x = " << batch[i][0];
  }
}

TEST(Batches, ReorderingThePointsReordersTheResults) {
  Model m = divergent_model();
  auto ev = m.make_evaluator();
  auto pts = random_points(613, 11);
  std::vector<std::array<double, 3>> rev(pts.rbegin(), pts.rend());
  Batch a, b;
  evaluate(*ev, m.output_count(), pts, a);
  evaluate(*ev, m.output_count(), rev, b);
  for (int i = 0; i < 613; ++i)
    for (int o = 0; o < m.output_count(); ++o)
      ASSERT_EQ(a.out[static_cast<size_t>(o) * 613 + i], b.out[static_cast<size_t>(o) * 613 + (612 - i)]);
}

TEST(Threads, SeveralThreadsSharingOneModelGetTheSameResults) {
  Model m = divergent_model();
  auto pts = random_points(5000, 3);
  Batch ref;
  evaluate(*m.make_evaluator(), m.output_count(), pts, ref);
  std::vector<Batch> got(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      auto ev = m.make_evaluator();
      for (int rep = 0; rep < 3; ++rep) evaluate(*ev, m.output_count(), pts, got[t]);
    });
  for (auto& th : threads) th.join();
  for (const Batch& g : got) {
    EXPECT_EQ(g.out, ref.out);
    EXPECT_EQ(g.err, ref.err);
  }
}

}  // namespace
}  // namespace hfvox::test
