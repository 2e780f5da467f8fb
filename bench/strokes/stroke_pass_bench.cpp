// Time per frame of the stroke pass on a 640x480 steam-like map with four levels (the
// settings of thesis Figure 12c: widths 1 to 3 pixels). Run: build/bin/npr_stroke_bench
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "level_maps.h"
#include "npr/stroke_pass.h"

namespace {

npr::StrokeStyle figure12cStyle(bool coherent) {
  npr::StrokeStyle style;
  style.levels = {{{0.05f, 0.05f, 0.05f, 0, 0}, 1.0f},
                  {{0.20f, 0.20f, 0.20f, 0, 0}, 2.0f},
                  {{0.30f, 0.30f, 0.30f, 0, 0}, 2.0f},
                  {{0.40f, 0.40f, 0.40f, 0, 0}, 3.0f}};
  style.coherent = coherent;
  return style;
}

void strokesCounters(benchmark::State& state, const std::vector<npr::Stroke>& strokes) {
  int kept = 0;
  for (const auto& s : strokes) kept += s.kept;
  state.counters["strokes"] = double(strokes.size());
  state.counters["kept"] = kept;
}

void BM_ExtractStrokes640x480(benchmark::State& state) {
  const auto map = npr::testing::steamLevelMap(640, 480);
  const auto style = figure12cStyle(true);
  std::vector<npr::Stroke> strokes;
  for (auto _ : state) {
    strokes = npr::extractStrokes(map.view(), style);
    benchmark::DoNotOptimize(strokes.data());
  }
  strokesCounters(state, strokes);
}

void BM_DrawStrokes640x480(benchmark::State& state) {
  const auto map = npr::testing::steamLevelMap(640, 480);
  const auto style = figure12cStyle(true);
  const auto strokes = npr::extractStrokes(map.view(), style);
  std::vector<float> image(640 * 480 * 4, 1.0f);
  for (auto _ : state) {
    npr::drawStrokes(strokes, style, {image.data(), 640, 480});
    benchmark::ClobberMemory();
  }
  strokesCounters(state, strokes);
}

// Drawing with each brush (issue 16): 0 plain, 1 pencil, 2 ink, 3 chalk, 4 an image brush of
// 48 x 24 texels (nine bristles) stamped every 0.2 widths, 5 plain with taper 0.8 and jitter 1.5.
void BM_DrawStrokesWithBrush640x480(benchmark::State& state) {
  const auto map = npr::testing::steamLevelMap(640, 480);
  auto style = figure12cStyle(true);
  std::vector<float> bristles;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 48; ++x) bristles.push_back(float(0.5 + 0.5 * std::cos(y * 2.2)) * float(std::sin(3.14159 * (x + 0.5) / 48)));
  const auto image = std::make_shared<const npr::BrushImage>(48, 24, bristles);
  for (auto& l : style.levels) {
    const int kind = int(state.range(0));
    if (kind == 5) {
      l.taper = 0.8;
      l.jitter = 1.5;
    } else {
      l.brush.kind = npr::BrushKind(kind);
      l.brush.image = kind == 4 ? image : nullptr;
      l.brush.spacing = 0.2;
    }
  }
  const auto strokes = npr::extractStrokes(map.view(), style);
  std::vector<float> pixels(640 * 480 * 4, 1.0f);
  for (auto _ : state) {
    npr::drawStrokes(strokes, style, {pixels.data(), 640, 480});
    benchmark::ClobberMemory();
  }
  strokesCounters(state, strokes);
}

// The whole pass as the renderer runs it once per frame (coherent or the thesis's order).
void BM_StrokePassPerFrame640x480(benchmark::State& state) {
  const auto map = npr::testing::steamLevelMap(640, 480);
  const auto style = figure12cStyle(state.range(0) != 0);
  const std::vector<float> traced(640 * 480 * 4, 1.0f);
  std::vector<float> image = traced;
  std::vector<npr::Stroke> strokes;
  for (auto _ : state) {
    state.PauseTiming();
    image = traced;
    state.ResumeTiming();
    strokes = npr::applyStrokePass(map.view(), style, {image.data(), 640, 480});
    benchmark::ClobberMemory();
  }
  strokesCounters(state, strokes);
}

// Not a speed figure: the flicker of a slow camera move. The map pans down one pixel per
// frame while its turbulence drifts a little; after undoing the pan, consecutive frames are
// compared. Counters: `changed` = share of stroke pixels (coverage >= 0.25 in either frame)
// whose coverage changes by more than 0.25 (includes strokes sliding by a pixel); `popped` =
// share of clearly drawn pixels (>= 0.5) with nothing drawn within one pixel in the other
// frame (strokes appearing or vanishing: the flicker the coherent keep choice is for).
void BM_FlickerOfASlowPan320x240(benchmark::State& state) {
  const int w = 320, h = 240, frames = 8;
  const auto style = figure12cStyle(state.range(0) != 0);
  auto strokeCoverage = [&](int frame) {
    const auto map = npr::testing::steamLevelMap(w, h, 0.01 * frame).shifted(0, frame);
    std::vector<float> image(std::size_t(w) * h * 4, 0.0f);  // transparent: alpha = coverage
    npr::applyStrokePass(map.view(), style, {image.data(), w, h});
    std::vector<float> alpha(std::size_t(w) * h, 0.0f);
    for (int y = frame; y < h; ++y)  // undo the pan
      for (int x = 0; x < w; ++x) alpha[std::size_t(y - frame) * w + x] = image[(std::size_t(y) * w + x) * 4 + 3];
    return alpha;
  };
  auto nearest = [&](const std::vector<float>& a, int x, int y) {
    float m = 0.0f;
    for (int j = std::max(0, y - 1); j <= std::min(h - 1, y + 1); ++j)
      for (int i = std::max(0, x - 1); i <= std::min(w - 1, x + 1); ++i) m = std::max(m, a[std::size_t(j) * w + i]);
    return m;
  };
  double changedShare = 0, poppedShare = 0;
  for (auto _ : state) {
    changedShare = poppedShare = 0;
    auto previous = strokeCoverage(0);
    for (int f = 1; f < frames; ++f) {
      auto current = strokeCoverage(f);
      std::size_t stroke = 0, changed = 0, drawn = 0, popped = 0;
      for (int y = 0; y < h - frames; ++y)
        for (int x = 0; x < w; ++x) {
          const float a = previous[std::size_t(y) * w + x], b = current[std::size_t(y) * w + x];
          if (a >= 0.25f || b >= 0.25f) {
            ++stroke;
            changed += std::abs(a - b) > 0.25f;
          }
          if (a >= 0.5f || b >= 0.5f) {
            ++drawn;
            popped += (a >= 0.5f && nearest(current, x, y) < 0.1f) || (b >= 0.5f && nearest(previous, x, y) < 0.1f);
          }
        }
      changedShare += double(changed) / double(stroke) / (frames - 1);
      poppedShare += double(popped) / double(drawn) / (frames - 1);
      previous = std::move(current);
    }
  }
  state.counters["changed"] = changedShare;
  state.counters["popped"] = poppedShare;
}

}  // namespace

BENCHMARK(BM_FlickerOfASlowPan320x240)->Arg(1)->Arg(0)->ArgName("coherent")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExtractStrokes640x480)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DrawStrokes640x480)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DrawStrokesWithBrush640x480)->DenseRange(0, 5)->ArgName("brush")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StrokePassPerFrame640x480)->Arg(1)->Arg(0)->ArgName("coherent")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
