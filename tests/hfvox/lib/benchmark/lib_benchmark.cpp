// Google Benchmark of the library functions the steam model spends its time in (thesis Figure
// 9): hfConvCurve on the 9-segment steam skeleton and hfA_Turbulence(x, 1.5), called through
// the registry as the interpreter calls them, over the points of a 200^3 grid's slab: once per
// point (Fn), and in batches of 256 points (BatchFn, as the evaluator calls them), the batch
// kernels also at each instruction set level (argument: 0 scalar, 1 AVX2, 2 AVX-512).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "lib/cauchy_segments.h"
#include "lib/library.h"
#include "lib/noise.h"
#include "lib/simd_level.h"

namespace hfvox::lib {
namespace {

std::vector<double> steam_vertices() {
  std::vector<double> v;
  for (double y : {-6.0, -5.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0, 8.0, 10.0}) v.insert(v.end(), {0.0, y, 0.0});
  return v;
}

// Points of one z-slice of the thesis's 200^3 grid over [-8, 8]^3.
std::vector<double> slice_points() {
  std::vector<double> p;
  for (int j = 0; j < 200; ++j)
    for (int i = 0; i < 200; ++i) p.insert(p.end(), {-8.0 + 16.0 * (i + 0.5) / 200, -8.0 + 16.0 * (j + 0.5) / 200, 0.52});
  return p;
}

void BM_ConvCurveSteam(benchmark::State& state) {
  const Function* f = find_function("hfconvcurve");
  std::vector<double> v = steam_vertices(), s(9, 1.5), x(3), T = {0.1};
  const std::vector<double> pts = slice_points();
  NoiseTables noise;
  CallContext ctx(&noise);
  ArrayRef args[4] = {{x.data(), 3}, {v.data(), 30}, {s.data(), 9}, {T.data(), 1}};
  double sum = 0;
  for (auto _ : state) {
    for (size_t k = 0; k < pts.size(); k += 3) {
      x[0] = pts[k]; x[1] = pts[k + 1]; x[2] = pts[k + 2];
      sum += f->fn(args, 4, ctx);
    }
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(pts.size() / 3));
}
BENCHMARK(BM_ConvCurveSteam);

void BM_ConvCurveSteamScalarKernel(benchmark::State& state) {
  std::vector<double> v = steam_vertices(), s(9, 1.5);
  const std::vector<double> pts = slice_points();
  detail::PreparedSegments segs;
  detail::prepare_segments(v.data(), v.data() + 3, s.data(), 9, &segs);
  double sum = 0;
  for (auto _ : state) {
    for (size_t k = 0; k < pts.size(); k += 3) sum += detail::cauchy_segments_scalar(segs, &pts[k]);
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(pts.size() / 3));
}
BENCHMARK(BM_ConvCurveSteamScalarKernel);

void BM_TurbulenceSteam(benchmark::State& state) {
  const Function* f = find_function("hfa_turbulence");
  std::vector<double> x(3), freq = {state.range(0) / 100.0};
  const std::vector<double> pts = slice_points();
  NoiseTables noise;
  CallContext ctx(&noise);
  ArrayRef args[2] = {{x.data(), 3}, {freq.data(), 1}};
  double sum = 0;
  for (auto _ : state) {
    for (size_t k = 0; k < pts.size(); k += 3) {
      x[0] = pts[k]; x[1] = pts[k + 1]; x[2] = pts[k + 2];
      sum += f->fn(args, 2, ctx);
    }
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(pts.size() / 3));
}
BENCHMARK(BM_TurbulenceSteam)->Arg(150)->Arg(105)->Arg(800);

// The slice's points as coordinate rows (x, y, z), in batches of 256 as the evaluator runs them.
struct SliceRows {
  std::vector<double> x, y, z;
  SliceRows() {
    const std::vector<double> p = slice_points();
    for (size_t k = 0; k < p.size(); k += 3) {
      x.push_back(p[k]);
      y.push_back(p[k + 1]);
      z.push_back(p[k + 2]);
    }
  }
  int size() const { return static_cast<int>(x.size()); }
};
constexpr int kBatch = 256;

void BM_ConvCurveSteamBatch(benchmark::State& state) {
  const Function* f = find_function("hfconvcurve");
  std::vector<double> v = steam_vertices(), s(9, 1.5), T = {0.1}, out(kBatch);
  const SliceRows rows;
  NoiseTables noise;
  std::vector<std::uint32_t> err(kBatch);
  BatchContext ctx(&noise, err.data());
  double sum = 0;
  for (auto _ : state) {
    for (int b = 0; b < rows.size(); b += kBatch) {
      const int n = std::min(kBatch, rows.size() - b);
      const double* p[3] = {&rows.x[b], &rows.y[b], &rows.z[b]};
      BatchArg args[4] = {{nullptr, p, 3}, {v.data(), nullptr, 30}, {s.data(), nullptr, 9}, {T.data(), nullptr, 1}};
      f->batch(args, 4, n, out.data(), ctx);
      sum += out[0];
    }
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * rows.size());
}
BENCHMARK(BM_ConvCurveSteamBatch);

void BM_ConvCurveSteamPointsKernel(benchmark::State& state) {
  const auto level = static_cast<detail::SimdLevel>(state.range(0));
  if (!detail::simd_level_supported(level)) {
    state.SkipWithError("instruction set not supported by this CPU");
    return;
  }
  std::vector<double> v = steam_vertices(), s(9, 1.5), out(kBatch);
  const SliceRows rows;
  detail::PreparedSegments segs;
  detail::prepare_segments(v.data(), v.data() + 3, s.data(), 9, &segs);
  double sum = 0;
  for (auto _ : state) {
    for (int b = 0; b < rows.size(); b += kBatch) {
      const int n = std::min(kBatch, rows.size() - b);
      detail::cauchy_points(segs, &rows.x[b], &rows.y[b], &rows.z[b], n, out.data(), level);
      sum += out[0];
    }
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * rows.size());
  state.SetLabel(detail::simd_level_name(level));
}
BENCHMARK(BM_ConvCurveSteamPointsKernel)->Arg(0)->Arg(1)->Arg(2);

void BM_TurbulenceSteamBatch(benchmark::State& state) {
  const auto level = static_cast<detail::SimdLevel>(state.range(1));
  if (!detail::simd_level_supported(level)) {
    state.SkipWithError("instruction set not supported by this CPU");
    return;
  }
  const double freq = state.range(0) / 100.0;
  std::vector<double> out(kBatch);
  const SliceRows rows;
  NoiseTables noise;
  double sum = 0;
  for (auto _ : state) {
    for (int b = 0; b < rows.size(); b += kBatch) {
      const int n = std::min(kBatch, rows.size() - b);
      noise.turbulence_points(&rows.x[b], &rows.y[b], &rows.z[b], freq, n, out.data(), level);
      sum += out[0];
    }
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * rows.size());
  state.SetLabel(detail::simd_level_name(level));
}
BENCHMARK(BM_TurbulenceSteamBatch)->Args({150, 0})->Args({150, 2})->Args({800, 2});

// The inclusion functions (Function::interval) on boxes of k x k x k voxels of the 200^3 grid
// (argument: k, 8 or 32 as the adaptive voxelizer's blocks), one box per voxel of the slice:
// items/s compare with the per-point calls above (an interval call per box, not per point).
template <class MakeArgs>
void interval_calls(benchmark::State& state, const char* name, MakeArgs make_args) {
  const Function* f = find_function(name);
  const double h = 0.5 * 16.0 / 200 * static_cast<double>(state.range(0));
  const std::vector<double> pts = slice_points();
  NoiseTables noise;
  IntervalContext ctx(&noise);
  std::vector<std::vector<Interval>> args = make_args();  // no in-out arrays: reused
  std::vector<IntervalRef> refs;
  for (auto& a : args) refs.push_back({a.data(), static_cast<int>(a.size())});
  double sum = 0;
  for (auto _ : state) {
    for (size_t k = 0; k < pts.size(); k += 3) {
      for (int i = 0; i < 3; ++i) args[0][i] = {pts[k + i] - h, pts[k + i] + h};
      sum += f->interval(refs.data(), static_cast<int>(refs.size()), ctx).hi;
    }
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(pts.size() / 3));
}

std::vector<Interval> points(const std::vector<double>& v) {
  std::vector<Interval> r;
  for (double e : v) r.push_back(Interval::point(e));
  return r;
}

void BM_ConvCurveSteamInterval(benchmark::State& state) {
  const std::vector<Interval> v = points(steam_vertices()), s = points(std::vector<double>(9, 1.5));
  interval_calls(state, "hfconvcurve", [&] {
    return std::vector<std::vector<Interval>>{std::vector<Interval>(3), v, s, {Interval::point(0.1)}};
  });
}
BENCHMARK(BM_ConvCurveSteamInterval)->Arg(8)->Arg(32);

void BM_TurbulenceSteamInterval(benchmark::State& state) {
  interval_calls(state, "hfa_turbulence", [] {
    return std::vector<std::vector<Interval>>{std::vector<Interval>(3), {Interval::point(1.5)}};
  });
}
BENCHMARK(BM_TurbulenceSteamInterval)->Arg(1)->Arg(8)->Arg(32);

}  // namespace
}  // namespace hfvox::lib
