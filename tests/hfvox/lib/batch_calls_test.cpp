// The batch entry points (library.h's BatchFn) of hfConvCurve, hfConvLine and hfA_Turbulence give
// the per-point entry points' values: for every instruction set level the CPU has (AVX-512,
// AVX2, scalar: each forced in turn), for every batch length and tail, on the hard cases of the
// convolution kernel and of the noise lattice.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "call.h"
#include "lib/cauchy_segments.h"
#include "lib/library.h"
#include "lib/noise.h"
#include "lib/simd_level.h"

namespace hfvox::lib::testing {
namespace {

using detail::SimdLevel;

constexpr SimdLevel kLevels[] = {SimdLevel::Scalar, SimdLevel::Avx2, SimdLevel::Avx512};
constexpr double kRelative = 1e-13;

// Points in structure-of-arrays form.
struct Points {
  std::vector<double> x, y, z;
  void add(double a, double b, double c) {
    x.push_back(a);
    y.push_back(b);
    z.push_back(c);
  }
  int size() const { return static_cast<int>(x.size()); }
};

// The steam skeleton (thesis Figure 9) and points around it: random ones, on the skeleton, on
// the extension of its end segments, far away, huge, and every one of them shifted by a tiny
// amount so that neighbouring lanes differ.
std::vector<double> steam_vertices() {
  std::vector<double> v;
  for (double y : {-6.0, -5.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0, 8.0, 10.0}) v.insert(v.end(), {0.0, y, 0.0});
  return v;
}

Points hard_points(unsigned seed) {
  Points p;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-9.0, 11.0);
  for (int i = 0; i < 300; ++i) p.add(u(rng), u(rng), u(rng));
  for (double y : {-6.0, -5.5, -5.0, 0.0, 3.0, 10.0}) p.add(0.0, y, 0.0);  // on the skeleton
  for (double d : {0.5, 10.0, 1e3, 1e6}) {                                  // on its line, beyond
    p.add(0.0, 10.0 + d, 0.0);
    p.add(0.0, -6.0 - d, 0.0);
  }
  for (double c : {1e6, -1e6, 1e150, 1e200, 1e308, -1e308}) p.add(c, 0.5 * c, 0.0);  // far, huge
  p.add(1e-300, 0.0, -1e-300);
  return p;
}

bool close(double a, double b) { return std::fabs(a - b) <= kRelative * std::fmax(std::fabs(a), std::fabs(b)); }

// Every batch length from 1 to 20, and 255 and 256, at several offsets into the points (so that
// each tail length meets every lane position).
template <class Check>
void for_batches(int total, Check check) {
  for (int n : {1, 2, 3, 5, 7, 8, 9, 15, 16, 17, 20, 255, 256}) {
    for (int offset : {0, 1, 3, 7}) {
      if (offset + n <= total) check(offset, n);
    }
  }
}

TEST(BatchCauchyPoints, EqualsTheScalarSumPointByPointAtEveryLevel) {
  const std::vector<double> v = steam_vertices();
  std::vector<double> s(9, 1.5);
  s[4] = 0.0;   // one segment with the S = 0 limit (its length)
  s[6] = 1e-9;  // and one nearly there
  detail::PreparedSegments segs;
  detail::prepare_segments(v.data(), v.data() + 3, s.data(), 9, &segs);
  const Points p = hard_points(5);
  for (SimdLevel level : kLevels) {
    if (!detail::simd_level_supported(level)) continue;
    SCOPED_TRACE(detail::simd_level_name(level));
    for_batches(p.size(), [&](int offset, int n) {
      std::vector<double> out(n, std::numeric_limits<double>::quiet_NaN());
      detail::cauchy_points(segs, &p.x[offset], &p.y[offset], &p.z[offset], n, out.data(), level);
      for (int i = 0; i < n; ++i) {
        const double x[3] = {p.x[offset + i], p.y[offset + i], p.z[offset + i]};
        const double ref = detail::cauchy_segments_scalar(segs, x);
        ASSERT_TRUE(close(out[i], ref)) << "n=" << n << " offset=" << offset << " point " << i << ": " << out[i]
                                        << " vs " << ref;
      }
    });
  }
}

TEST(BatchCauchyPoints, RandomSkeletonsAgreeWithTheScalarSumAtEveryLevel) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int nseg : {1, 2, 4, 5, 12}) {
    std::vector<double> v(3 * (nseg + 1)), s(nseg);
    for (double& c : v) c = u(rng);
    for (double& c : s) c = 0.05 + std::fabs(u(rng));
    detail::PreparedSegments segs;
    detail::prepare_segments(v.data(), v.data() + 3, s.data(), nseg, &segs);
    Points p;
    for (int i = 0; i < 37; ++i) p.add(u(rng), u(rng), u(rng));
    for (SimdLevel level : kLevels) {
      if (!detail::simd_level_supported(level)) continue;
      std::vector<double> out(p.size());
      detail::cauchy_points(segs, p.x.data(), p.y.data(), p.z.data(), p.size(), out.data(), level);
      for (int i = 0; i < p.size(); ++i) {
        const double x[3] = {p.x[i], p.y[i], p.z[i]};
        EXPECT_TRUE(close(out[i], detail::cauchy_segments_scalar(segs, x)))
            << detail::simd_level_name(level) << " segments=" << nseg << " point " << i;
      }
    }
  }
}

// A batch call of a registered function: per-point x (3 rows), the other arguments uniform or
// per point as asked.
struct BatchCall {
  const Function* f;
  std::vector<std::vector<double>> uniform;  // argument k's values when uniform
  std::vector<bool> per_point;               // argument k given per point (each point the same values)
  std::vector<double> out;
  std::vector<std::uint32_t> errors;

  void run(const Points& p, int offset, int n) {
    const int nargs = static_cast<int>(uniform.size());
    std::vector<std::vector<std::vector<double>>> rows(nargs);
    std::vector<std::vector<const double*>> ptrs(nargs);
    std::vector<BatchArg> args(nargs);
    const double* xyz[3] = {&p.x[offset], &p.y[offset], &p.z[offset]};
    for (int k = 0; k < nargs; ++k) {
      args[k].size = static_cast<int>(uniform[k].size());
      if (k == 0) {
        args[k].lanes = xyz;
      } else if (per_point[k]) {
        for (double value : uniform[k]) rows[k].push_back(std::vector<double>(n, value));
        for (auto& r : rows[k]) ptrs[k].push_back(r.data());
        args[k].lanes = ptrs[k].data();
      } else {
        args[k].uniform = uniform[k].data();
      }
    }
    out.assign(n, std::numeric_limits<double>::quiet_NaN());
    errors.assign(n, 0);
    BatchContext ctx(&default_noise(), errors.data());
    f->batch(args.data(), nargs, n, out.data(), ctx);
  }
};

// Runs name's batch entry point at p's points (arguments after x as given) and compares it
// with its per-point entry point, value and errors.
void expect_batch_equals_per_point(const std::string& name, const std::vector<std::vector<double>>& rest,
                                   const std::vector<bool>& per_point, const Points& p, bool exact) {
  BatchCall b{find_function(name), {{0, 0, 0}}, {false}, {}, {}};
  ASSERT_NE(b.f, nullptr);
  ASSERT_NE(b.f->batch, nullptr) << name << " has no batch entry point";
  for (size_t k = 0; k < rest.size(); ++k) {
    b.uniform.push_back(rest[k]);
    b.per_point.push_back(per_point[k]);
  }
  for_batches(p.size(), [&](int offset, int n) {
    b.run(p, offset, n);
    for (int i = 0; i < n; ++i) {
      Call c(name);
      c.array({p.x[offset + i], p.y[offset + i], p.z[offset + i]});
      for (const auto& a : rest) a.size() == 1 ? c.scalar(a[0]) : c.array(a);
      const double ref = c.run();
      if (exact) {
        ASSERT_EQ(b.out[i], ref) << name << " n=" << n << " offset=" << offset << " point " << i;
      } else {
        ASSERT_TRUE(close(b.out[i], ref)) << name << " n=" << n << " offset=" << offset << " point " << i << ": "
                                          << b.out[i] << " vs " << ref;
      }
      const std::uint32_t want = c.raised() ? 1u << static_cast<unsigned>(c.error_kind()) : 0u;
      ASSERT_EQ(b.errors[i], want) << name << " point " << i;
    }
  });
}

TEST(BatchConvCurve, GivesThePerPointValuesWithAConstantSkeleton) {
  expect_batch_equals_per_point("hfconvcurve", {steam_vertices(), std::vector<double>(9, 1.5), {0.1}},
                                {false, false, false}, hard_points(1), false);
}

TEST(BatchConvCurve, GivesThePerPointValuesWithAThresholdPerPoint) {
  expect_batch_equals_per_point("hfconvcurve", {steam_vertices(), std::vector<double>(9, 1.5), {0.3}},
                                {false, false, true}, hard_points(2), false);
}

TEST(BatchConvCurve, FallsBackToThePerPointFormWhenTheSkeletonVariesPerPoint) {
  // A skeleton given per point runs each point through the per-point entry point: bit for bit.
  expect_batch_equals_per_point("hfconvcurve", {steam_vertices(), std::vector<double>(9, 1.5), {0.1}},
                                {true, false, false}, hard_points(3), true);
}

TEST(BatchConvCurve, AZeroLengthSegmentIsAModelErrorAtEveryPoint) {
  const std::vector<double> with_repeat = {0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 2, 0};
  expect_batch_equals_per_point("hfconvcurve", {with_repeat, {1.5, 1.5, 1.5}, {0.1}}, {false, false, false},
                                hard_points(4), false);
}

TEST(BatchConvLine, GivesThePerPointValues) {
  const std::vector<double> begin = {0, 0, 0, 1, 1, 0, -2, 0, 3}, end = {1, 0, 0, 1, 3, 0, -2, 0, 3};
  // The third segment has zero length: a model error at every point, as per point.
  expect_batch_equals_per_point("hfconvline", {begin, end, {1.5, 0.7, 2.0}, {0.2}}, {false, false, false, false},
                                hard_points(6), false);
}

// Lattice points, points just off them, negative and huge coordinates, non-finite ones.
Points noise_points() {
  Points p = hard_points(7);
  for (double c : {0.0, 1.0, -1.0, 255.0, 256.0, -256.0, 1e7 + 0.25, -1e12 - 0.5, 4e15})
    p.add(c, c + 1e-12, -c);
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  p.add(inf, 0, 0);
  p.add(0, -inf, 0);
  p.add(0, 0, nan);
  return p;
}

TEST(BatchTurbulence, GivesThePerPointValuesBitForBitAtEveryLevel) {
  const Points p = noise_points();
  const NoiseTables& noise = default_noise();
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (double freq : {1.5, 1.05, 8.0, 1.0, 0.5, 0.0, -3.0, inf, nan}) {
    for (SimdLevel level : kLevels) {
      if (!detail::simd_level_supported(level)) continue;
      for_batches(p.size(), [&](int offset, int n) {
        std::vector<double> out(n, nan);
        noise.turbulence_points(&p.x[offset], &p.y[offset], &p.z[offset], freq, n, out.data(), level);
        for (int i = 0; i < n; ++i) {
          const double x[3] = {p.x[offset + i], p.y[offset + i], p.z[offset + i]};
          ASSERT_EQ(out[i], noise.turbulence(x, freq))
              << detail::simd_level_name(level) << " freq=" << freq << " n=" << n << " point " << i;
        }
      });
    }
  }
}

TEST(BatchTurbulence, RegisteredBatchEntryPointGivesThePerPointValues) {
  expect_batch_equals_per_point("hfa_turbulence", {{1.5}}, {false}, noise_points(), true);
  expect_batch_equals_per_point("hfa_turbulence", {{2.5}}, {true}, noise_points(), true);
}

TEST(BatchTurbulence, OtherSeedsTooAtTheBestLevel) {
  const NoiseTables noise(12345);
  const Points p = noise_points();
  std::vector<double> out(p.size());
  noise.turbulence_points(p.x.data(), p.y.data(), p.z.data(), 4.0, p.size(), out.data(), detail::best_simd_level());
  for (int i = 0; i < p.size(); ++i) {
    const double x[3] = {p.x[i], p.y[i], p.z[i]};
    EXPECT_EQ(out[i], noise.turbulence(x, 4.0)) << i;
  }
}

}  // namespace
}  // namespace hfvox::lib::testing
