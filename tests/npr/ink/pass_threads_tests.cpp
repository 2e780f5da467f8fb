// Specification of the pen-and-ink pass's threads (npr/row_bands.h): the lines, the hatching and
// the whole frame pass give the same result, bit for bit, at any thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "ink_scene.h"
#include "npr/frame_record.h"
#include "npr/hatching.h"
#include "npr/ink_lines.h"
#include "npr/row_bands.h"

namespace npr {
namespace {

using test::PinholeCamera;

const int kThreadCounts[] = {1, 2, 3, 8};

// Small balls stacked from the top of the picture to the bottom in front of a large one that
// fills it: silhouettes in every band of rows, whatever the thread count.
struct StackedBalls {
  PinholeCamera camera{{0, 0, -10}, {0, 0, 0}, 30.0, 96, 96};
  test::Balls density{{{{-0.8, -2.4, 0}, 1.0},
                       {{0.8, -1.6, 0}, 1.0},
                       {{-0.8, -0.8, 0}, 1.0},
                       {{0.8, 0.0, 0}, 1.0},
                       {{-0.8, 0.8, 0}, 1.0},
                       {{0.8, 1.6, 0}, 1.0},
                       {{-0.8, 2.4, 0}, 1.0},
                       {{0, 0, 10}, 16.0}}};
  std::vector<SurfaceSample> samples = test::traceSurfaces(camera, density, test::upTo(40.0, true));
  SurfaceImageView view() const { return {samples.data(), camera.width, camera.height}; }
};

// The bump of ink_lines_tests seen from above: a suggestive contour on a circle.
struct BumpFromAbove {
  PinholeCamera camera{{0, 12, 0}, {0, 0, 0}, 30.0, 96, 96, {0, 0, 1}};
  test::Bump bump{1.0, 1.5, 1.0};
  std::vector<SurfaceSample> samples = test::traceSurfaces(camera, bump, test::upTo(30.0, true));
  SurfaceImageView view() const { return {samples.data(), camera.width, camera.height}; }
};

const StackedBalls& stackedBalls() {
  static const StackedBalls scene;
  return scene;
}

LineStyle silhouettesAndSuggestive() {
  LineStyle l;
  l.silhouettes = true;
  l.suggestive = true;
  l.suggestiveThreshold = 0.0;
  l.width = 1.5;
  return l;
}

// The rows [first, last) as forEachRowBand cuts them for `threads`.
std::vector<std::pair<int, int>> bandsOf(int first, int last, int threads) {
  std::vector<std::pair<int, int>> out(std::size_t(rowBandCount(last - first, threads)));
  forEachRowBand(first, last, threads, [&](int band, int begin, int end) { out[std::size_t(band)] = {begin, end}; });
  return out;
}

// A mid-grey opaque image with the segments drawn in black.
std::vector<float> drawn(const std::vector<InkSegment>& segments, int width, int height, int threads) {
  std::vector<float> pixels(std::size_t(width) * std::size_t(height) * 4, 0.5f);
  for (std::size_t i = 3; i < pixels.size(); i += 4) pixels[i] = 1.0f;
  drawInkSegments(segments, StrokeColour{}, {RgbaImageView{pixels.data(), width, height}}, threads);
  return pixels;
}

// Whether every band of rows of 8 threads holds a pixel that differs between the images: a band
// dropped or drawn wrongly by its thread would show.
bool changedInEveryBand(const std::vector<float>& a, const std::vector<float>& b, int width, int height) {
  for (const auto& [begin, end] : bandsOf(0, height, 8)) {
    bool changed = false;
    for (std::size_t i = std::size_t(begin) * std::size_t(width) * 4; i < std::size_t(end) * std::size_t(width) * 4; ++i)
      changed = changed || a[i] != b[i];
    if (!changed) return false;
  }
  return true;
}

bool sameSegments(const std::vector<InkSegment>& a, const std::vector<InkSegment>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].from.x != b[i].from.x || a[i].from.y != b[i].from.y || a[i].to.x != b[i].to.x || a[i].to.y != b[i].to.y ||
        a[i].width != b[i].width || a[i].kind != b[i].kind)
      return false;
  return true;
}

TEST(RowBands, EveryRowIsInExactlyOneBandAndNoBandIsEmpty) {
  for (int threads : {0, 1, 2, 3, 8, 50})
    for (int rows : {0, 1, 2, 7, 96}) {
      std::vector<std::atomic<int>> seen(std::size_t(rows) + 5);
      std::atomic<int> bands{0};
      forEachRowBand(5, 5 + rows, threads, [&](int, int begin, int end) {
        EXPECT_LT(begin, end);
        for (int y = begin; y < end; ++y) ++seen[std::size_t(y)];
        ++bands;
      });
      EXPECT_EQ(bands.load(), rowBandCount(rows, threads));
      EXPECT_EQ(rowBandCount(rows, threads), rows == 0 ? 0 : std::min(std::max(threads, 1), rows));
      for (int y = 5; y < 5 + rows; ++y) EXPECT_EQ(seen[std::size_t(y)].load(), 1) << rows << " rows, " << threads;
    }
}

TEST(RowBands, AnExceptionInABandReachesTheCallerAfterAllBandsFinish) {
  std::atomic<int> finished{0};
  EXPECT_THROW(forEachRowBand(0, 8, 4,
                              [&](int band, int, int) {
                                ++finished;
                                if (band == 2) throw std::runtime_error("band 2");
                              }),
               std::runtime_error);
  EXPECT_EQ(finished.load(), 4);
}

TEST(InkThreads, TheLinesPassGivesTheSameLinesAndImageAt1_2_3And8Threads) {
  const StackedBalls& scene = stackedBalls();
  const LineStyle style = silhouettesAndSuggestive();
  const std::vector<InkSegment> one = findInkLines(scene.view(), style, 1);
  const std::vector<float> image = drawn(one, 96, 96, 1);
  // Not trivial: lines of both kinds, and ink in every band of 8 threads' rows.
  ASSERT_TRUE(std::any_of(one.begin(), one.end(), [](const InkSegment& g) { return g.kind == InkLineKind::Silhouette; }));
  ASSERT_TRUE(changedInEveryBand(image, drawn({}, 96, 96, 1), 96, 96));
  for (int threads : kThreadCounts) {
    EXPECT_TRUE(sameSegments(findInkLines(scene.view(), style, threads), one)) << threads << " threads";
    EXPECT_EQ(drawn(one, 96, 96, threads), image) << threads << " threads";
  }
}

TEST(InkThreads, SuggestiveContoursAreTheSameAt1_2_3And8Threads) {
  const BumpFromAbove scene;
  const LineStyle style = silhouettesAndSuggestive();
  const std::vector<InkSegment> one = findInkLines(scene.view(), style, 1);
  ASSERT_TRUE(std::any_of(one.begin(), one.end(), [](const InkSegment& g) { return g.kind == InkLineKind::Suggestive; }));
  // the circle crosses the borders between bands of 8 threads' rows
  const auto [lowest, highest] = std::minmax_element(one.begin(), one.end(), [](const InkSegment& a, const InkSegment& b) {
    return a.from.y < b.from.y;
  });
  ASSERT_GT(highest->from.y - lowest->from.y, 2 * 96 / 8);
  const std::vector<float> image = drawn(one, 96, 96, 1);
  for (int threads : kThreadCounts) {
    EXPECT_TRUE(sameSegments(findInkLines(scene.view(), style, threads), one)) << threads << " threads";
    EXPECT_EQ(drawn(one, 96, 96, threads), image) << threads << " threads";
  }
}

TEST(InkThreads, TheCurvaturesSmoothingAndDerivativeAreTheSameAtAnyThreadCount) {
  const BumpFromAbove scene;
  const std::vector<double> k = smoothedRadialCurvature(scene.view(), 1);
  const std::vector<double> d = radialCurvatureDerivatives(scene.view(), k, 1);
  auto same = [](const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
    return true;
  };
  for (int threads : kThreadCounts) {
    EXPECT_TRUE(same(smoothedRadialCurvature(scene.view(), threads), k)) << threads << " threads";
    EXPECT_TRUE(same(radialCurvatureDerivatives(scene.view(), k, threads), d)) << threads << " threads";
  }
}

// The lit ball of hatching_tests: its rows (those showing the ball) hatched into an image.
struct LitBall {
  PinholeCamera camera{{0, 0, -10}, {0, 0, 0}, 40.0, 120, 120};
  test::Balls density{{{{0, 0, 0}, 4.0}}};
  std::vector<SurfaceSample> samples =
      test::traceSurfaces(camera, density, test::litUpTo(30.0, test::unit(Vec3{-1, 1, -0.3}), 3));
};

TEST(InkThreads, HatchingGivesTheSameImageAt1_2_3And8Threads) {
  const LitBall ball;
  const int W = 120;
  int top = 120, bottom = -1;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < W; ++x)
      if (ball.samples[std::size_t(y) * W + std::size_t(x)].level) top = std::min(top, y), bottom = y;
  ASSERT_LT(top, bottom);
  const int rows = bottom - top + 1;
  const SurfaceImageView band{ball.samples.data() + std::size_t(top) * W, W, rows};
  for (bool world : {false, true}) {
    HatchStyle h;
    h.spacing = world ? 0.2 : 5.0;
    h.worldAnchored = world;
    h.angle = 30.0;
    h.width = 1.0;
    h.cross = true;
    auto hatched = [&](int threads) {
      std::vector<float> pixels(std::size_t(W) * std::size_t(rows) * 4, 1.0f);
      drawHatching(h, 3, band, {RgbaImageView{pixels.data(), W, rows}}, top, threads);
      return pixels;
    };
    const std::vector<float> one = hatched(1);
    ASSERT_TRUE(changedInEveryBand(one, std::vector<float>(one.size(), 1.0f), W, rows)) << (world ? "world" : "screen");
    for (int threads : kThreadCounts) EXPECT_EQ(hatched(threads), one) << threads << " threads, world " << world;
  }
}

TEST(InkThreads, TheFramePassGivesTheSamePictureAt1_2_3And8Threads) {
  const StackedBalls& scene = stackedBalls();
  MediaStyle m = test::oneLevelCartoon();
  m.threshold->lines.push_back(silhouettesAndSuggestive());
  ASSERT_EQ(m.finalize(), "");
  auto passed = [&](int threads) {
    FrameRecord frame(96, 96);
    std::vector<float> white(96 * 96 * 5, 0.0f);
    for (std::size_t i = 0; i < scene.samples.size(); ++i)
      if (scene.samples[i].level) std::fill_n(white.begin() + std::ptrdiff_t(i * 5), 3, 1.0f);
    frame.storePixels(0, 0, 95, 95, white.data());
    for (int i = 0; i < 96 * 96; ++i) {
      const SurfaceSample& s = scene.samples[std::size_t(i)];
      if (!s.level) continue;
      CrossingResult r;
      r.level = 1;
      r.firstCrossing[0] = s.cameraDistance;
      frame.record(&m, i % 96, i / 96, r);
      frame.recordSurface(&m, i % 96, i / 96, s);
    }
    EXPECT_TRUE(frame.applyPass(threads));
    return std::make_pair(frame.pixels(), white);
  };
  const auto [one, traced] = passed(1);
  // 5 floats a pixel: compare as 4 so that the bands of rows line up with the pixels'.
  std::vector<float> a, b;
  for (std::size_t i = 0; i < one.size(); i += 5)
    for (int c = 0; c < 4; ++c) a.push_back(one[i + std::size_t(c)]), b.push_back(traced[i + std::size_t(c)]);
  ASSERT_TRUE(changedInEveryBand(a, b, 96, 96));
  for (int threads : kThreadCounts) EXPECT_EQ(passed(threads).first, one) << threads << " threads";
}

}  // namespace
}  // namespace npr
