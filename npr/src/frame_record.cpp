#include "npr/frame_record.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "npr/hatching.h"
#include "npr/ink_lines.h"
#include "npr/row_bands.h"
#include "npr/stroke_pass.h"

namespace npr {

LevelRecord::LevelRecord(const MediaStyle* style, int width, int height)
    : style_(style),
      width_(width),
      height_(height),
      levels_(int(style->thresholds.size())),
      merged_(std::size_t(width) * std::size_t(height), 0),
      depths_(std::size_t(width) * std::size_t(height) * std::size_t(levels_)) {
  if (style->strokesNeedBackground()) {
    background_.assign(std::size_t(width) * std::size_t(height) * 5, 0.0f);
    backgroundSet_.assign(std::size_t(width) * std::size_t(height), 0);
  }
  if (style->needsSurfaces()) surfaces_ = ZeroedArray<SurfaceSample>(std::size_t(width) * std::size_t(height));
  if (style->needsPixelScale()) {
    PixelScale none;
    none.a = std::numeric_limits<float>::quiet_NaN();
    scales_.assign(std::size_t(width) * std::size_t(height), none);
  }
}

void LevelRecord::recordSurface(int x, int y, const SurfaceSample& sample) {
  if (surfaces_.empty() || sample.level == 0) return;
  SurfaceSample& kept = surfaces_[index(x, y)];
  if (sample.level > kept.level || (sample.level == kept.level && sample.cameraDistance < kept.cameraDistance))
    kept = sample;
}

void LevelRecord::recordScale(int x, int y, const PixelScale& scale) {
  if (!scales_.empty()) scales_[index(x, y)] = scale;
}

double LevelRecord::worldPerPixelNear(double px, double py, int mergedLevel) const {
  double best = std::numeric_limits<double>::quiet_NaN();
  if (scales_.empty()) return best;
  const int x0 = int(std::floor(px - 0.5)), y0 = int(std::floor(py - 0.5));
  for (int y = y0; y <= y0 + 1; ++y)
    for (int x = x0; x <= x0 + 1; ++x) {
      if (x < 0 || y < 0 || x >= width_ || y >= height_ || merged_[index(x, y)] < mergedLevel) continue;
      const double s = scales_[index(x, y)].at(depth(x, y, mergedLevel));
      if (s > 0 && !(s >= best)) best = s;
    }
  return best;
}

void LevelRecord::recordBackground(int x, int y, const float rgbft[5]) {
  if (backgroundSet_.empty()) return;
  const std::size_t i = index(x, y);
  std::copy(rgbft, rgbft + 5, background_.begin() + std::ptrdiff_t(i * 5));
  backgroundSet_[i] = 1;
}

void LevelRecord::record(int x, int y, const CrossingResult& found) {
  const std::size_t i = index(x, y);
  const int level = std::min(found.level, levels_), reached = merged_[i];
  merged_[i] = std::uint8_t(std::max<int>(reached, level));
  float* d = &depths_[i * std::size_t(levels_)];
  // the depths of levels not reached before are +infinity (their memory still zero)
  for (int k = 0; k < level; ++k)
    d[k] = std::min(k < reached ? d[k] : std::numeric_limits<float>::infinity(), float(found.firstCrossing[k]));
}

float LevelRecord::depth(int x, int y, int mergedLevel) const {
  if (mergedLevel < 1 || mergedLevel > levels_ || mergedLevel > merged_[index(x, y)])
    return std::numeric_limits<float>::infinity();
  return depths_[index(x, y) * std::size_t(levels_) + std::size_t(mergedLevel - 1)];
}

std::vector<std::uint8_t> LevelRecord::strokeLevels() const {
  std::vector<std::uint8_t> out(merged_.size());
  for (std::size_t i = 0; i < merged_.size(); ++i) out[i] = std::uint8_t(style_->strokeLevel(merged_[i]));
  return out;
}

std::vector<std::uint8_t> LevelRecord::thresholdLevels() const {
  std::vector<std::uint8_t> out(merged_.size());
  for (std::size_t i = 0; i < merged_.size(); ++i) out[i] = std::uint8_t(style_->thresholdLevel(merged_[i]));
  return out;
}

// For `colour auto`: the colour behind the media in the rectangle, where the rays recorded it,
// else the traced pixel (no media in front of it there, so it is what lies behind). Empty when
// no level of the style needs it.
std::vector<float> FrameRecord::backgroundIn(const LevelRecord& record, const StrokeStyle& style, int left,
                                             int top, int w, int h) const {
  std::vector<float> out;
  if (!usesBackground(style)) return out;
  out.resize(std::size_t(w) * std::size_t(h) * 5);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* src = record.hasBackground(x + left, y + top)
                             ? record.background(x + left, y + top)
                             : &rgbft_[(std::size_t(y + top) * std::size_t(width_) + std::size_t(x + left)) * 5];
      std::copy(src, src + 5, out.begin() + std::ptrdiff_t((std::size_t(y) * std::size_t(w) + std::size_t(x)) * 5));
    }
  return out;
}

FrameRecord::FrameRecord(int width, int height)
    : width_(width), height_(height), rgbft_(std::size_t(width) * std::size_t(height) * 5, 0.0f) {}

LevelRecord* FrameRecord::recordOf(const MediaStyle* style) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& existing : records_)
    if (&existing->style() == style) return existing.get();
  records_.push_back(std::make_unique<LevelRecord>(style, width_, height_));
  return records_.back().get();
}

void FrameRecord::record(const MediaStyle* style, int x, int y, const CrossingResult& found) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_ || style == nullptr) return;
  // Each pixel's centre ray is traced by one thread, so pixels need no lock of their own.
  recordOf(style)->record(x, y, found);
}

void FrameRecord::recordBackground(const MediaStyle* style, int x, int y, const float rgbft[5]) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_ || style == nullptr) return;
  recordOf(style)->recordBackground(x, y, rgbft);
}

void FrameRecord::recordSurface(const MediaStyle* style, int x, int y, const SurfaceSample& sample) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_ || style == nullptr) return;
  recordOf(style)->recordSurface(x, y, sample);
}

void FrameRecord::recordScale(const MediaStyle* style, int x, int y, const PixelScale& scale) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_ || style == nullptr) return;
  recordOf(style)->recordScale(x, y, scale);
}

void FrameRecord::storePixels(int left, int top, int right, int bottom, const float* rgbft) {
  left = std::max(left, 0);
  top = std::max(top, 0);
  const int w = right - left + 1;
  for (int y = top; y <= bottom && y < height_; ++y) {
    const int n = std::min(right, width_ - 1) - left + 1;
    if (n <= 0) break;
    std::copy(rgbft + std::size_t(y - top) * std::size_t(w) * 5,
              rgbft + (std::size_t(y - top) * std::size_t(w) + std::size_t(n)) * 5,
              rgbft_.begin() + (std::size_t(y) * std::size_t(width_) + std::size_t(left)) * 5);
  }
}

std::vector<const LevelRecord*> FrameRecord::records() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<const LevelRecord*> out;
  for (const auto& r : records_) out.push_back(r.get());
  std::sort(out.begin(), out.end(), [](const LevelRecord* a, const LevelRecord* b) {
    return a->style().sequence < b->style().sequence;
  });
  return out;
}

std::vector<std::optional<Vec3>> FrameRecord::visiblePoints() const {
  std::vector<std::optional<Vec3>> out;
  std::vector<float> nearest;
  for (const LevelRecord* r : records()) {
    const SurfaceImageView s = r->surfaces();
    if (s.samples == nullptr) continue;
    out.resize(std::size_t(width_) * std::size_t(height_));
    nearest.resize(out.size(), std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < out.size(); ++i)
      if (s.samples[i].level != 0 && s.samples[i].cameraDistance < nearest[i]) {
        nearest[i] = s.samples[i].cameraDistance;
        out[i] = s.samples[i].point.vec();
      }
  }
  return out;
}

namespace {

// Block level k (1-based, index k) -> the merged level of its threshold: the first merged level
// whose block level is k.
std::vector<int> mergedLevelsOf(const std::vector<int>& levelOf) {
  std::vector<int> merged;
  for (std::size_t m = 1; m < levelOf.size(); ++m)
    while (int(merged.size()) <= levelOf[m]) merged.push_back(int(m));
  if (!merged.empty()) merged[0] = 0;
  return merged;
}

}  // namespace

bool FrameRecord::applyPass(int threads) {
  bool any = false;
  // Each style's hatching and lines first, then its cartoon outline, then its strokes on top.
  for (const LevelRecord* r : records()) {
    const MediaStyle& style = r->style();
    any = inkPass(*r, threads) || any;
    if (style.threshold && style.threshold->outline) {
      any = true;
      strokePass(*r, style.outlineStrokeStyle(), r->thresholdLevels(), mergedLevelsOf(style.thresholdLevelOf), threads);
    }
    if (style.strokes) {
      any = true;
      strokePass(*r, style.strokes->style, r->strokeLevels(), mergedLevelsOf(style.strokeLevelOf), threads);
    }
  }
  return any;
}

bool FrameRecord::inkPass(const LevelRecord& record, int threads) {
  const MediaStyle& style = record.style();
  if (!style.needsSurfaces()) return false;
  const SurfaceImageView surfaces = record.surfaces();
  const ThresholdStyle& levels = *style.threshold;
  const HatchStyle* hatch = levels.lit && levels.lit->hatch ? &*levels.lit->hatch : nullptr;
  std::vector<std::vector<InkSegment>> lines;
  for (const LineStyle& l : levels.lines) lines.push_back(findInkLines(surfaces, l, threads));
  // Only the rows that show a surface can change; only those that reached a level can.
  int top = height_, bottom = -1;
  for (int y = 0; y < height_; ++y) {
    bool reached = false;
    for (int x = 0; x < width_ && !reached; ++x) reached = record.mergedLevel(x, y) != 0;
    for (int x = 0; x < width_ && reached; ++x)
      if (surfaces.at(x, y).level != 0) {
        top = std::min(top, y);
        bottom = y;
        break;
      }
  }
  if (bottom < top) return true;
  const int rows = bottom - top + 1;
  const SurfaceImageView band{surfaces.samples + std::size_t(top) * std::size_t(width_), width_, rows};
  drawOver(0, top, width_, rows, [&](const RgbaImageView& colour, const RgbaImageView& coverage) {
    // The colours and the drawn opacity get the same coverage, computed once for both.
    const std::vector<RgbaImageView> images{colour, coverage};
    if (hatch) drawHatching(*hatch, levels.lit->tones, band, images, top, threads);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      std::vector<InkSegment> shifted = lines[i];
      for (InkSegment& g : shifted) g.from.y -= top, g.to.y -= top;
      drawInkSegments(shifted, levels.lines[i].colour, images, threads);
    }
  }, threads);
  return true;
}

void FrameRecord::strokePass(const LevelRecord& record, const StrokeStyle& style,
                             const std::vector<std::uint8_t>& levels, const std::vector<int>& mergedOf, int threads) {
  std::vector<Stroke> strokes = extractStrokes(LevelMapView{levels.data(), width_, height_}, style);
  // World widths: each stroke as wide as the level's depth at its ends asks (npr/world_width.h).
  for (Stroke& k : strokes) {
    const StrokeLevelStyle& look = style.levels[std::size_t(k.level - 1)];
    if (!look.units.world) continue;
    const int merged = mergedOf[std::size_t(k.level)];
    const double a = record.worldPerPixelNear(k.start.x, k.start.y, merged);
    const double b = record.worldPerPixelNear(k.end.x, k.end.y, merged);
    const double s = std::isfinite(a) && std::isfinite(b) ? 0.5 * (a + b) : (std::isfinite(a) ? a : b);
    k.width = float(pixelWidth(look.width, look.units, s));
  }

  // Only the rectangle the kept strokes can touch is converted and drawn: the rest of the
  // frame is untouched by definition, and fresh full-frame buffers cost more than the strokes.
  double x0 = width_, y0 = height_, x1 = 0, y1 = 0;
  for (const Stroke& k : strokes) {
    if (!k.kept) continue;
    const double m = 0.5 * k.width + 2.0;
    for (const StrokePoint& p : {k.start, k.control, k.end}) {
      x0 = std::min(x0, p.x - m);
      y0 = std::min(y0, p.y - m);
      x1 = std::max(x1, p.x + m);
      y1 = std::max(y1, p.y + m);
    }
  }
  const int left = std::max(0, int(std::floor(x0))), top = std::max(0, int(std::floor(y0)));
  const int right = std::min(width_, int(std::ceil(x1))), bottom = std::min(height_, int(std::ceil(y1)));
  if (right <= left || bottom <= top) return;
  const int w = right - left, h = bottom - top;
  for (Stroke& k : strokes)
    for (StrokePoint* p : {&k.start, &k.control, &k.end}) {
      p->x -= left;
      p->y -= top;
    }
  const std::vector<float> behind = backgroundIn(record, style, left, top, w, h);
  const BackgroundView background{behind.empty() ? nullptr : behind.data(), w, h};
  drawOver(left, top, w, h, [&](const RgbaImageView& colour, const RgbaImageView& coverage) {
    drawStrokes(strokes, style, colour, background);
    drawStrokes(strokes, style, coverage, background);
  }, threads);
}

// What is drawn goes over the traced colours as over an opaque picture (what the output file
// shows without an alpha channel) and, for the alpha channel, over nothing: the second image
// ends up holding each pixel's drawn opacity.
void FrameRecord::drawOver(int left, int top, int w, int h, const Draw& draw, int threads) {
  changedTop_ = changedTop_ < 0 ? top : std::min(changedTop_, top);
  changedBottom_ = std::max(changedBottom_, top + h - 1);
  const std::size_t n = std::size_t(w) * std::size_t(h);
  // Both are written row band by row band below (the coverage only where something is drawn).
  const std::unique_ptr<float[]> colour(new float[n * 4]);
  ZeroedArray<float> coverage(n * 4);
  forEachRowBand(0, h, threads, [&](int, int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) {
        const float* src = &rgbft_[(std::size_t(y + top) * std::size_t(width_) + std::size_t(x + left)) * 5];
        float* dst = &colour[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4];
        dst[0] = src[0];
        dst[1] = src[1];
        dst[2] = src[2];
        dst[3] = 1.0f;
      }
  });
  draw(RgbaImageView{colour.get(), w, h}, RgbaImageView{coverage.data(), w, h});
  forEachRowBand(0, h, threads, [&](int, int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) {
        float* dst = &rgbft_[(std::size_t(y + top) * std::size_t(width_) + std::size_t(x + left)) * 5];
        const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
        dst[0] = colour[i * 4 + 0];
        dst[1] = colour[i * 4 + 1];
        dst[2] = colour[i * 4 + 2];
        // What is drawn is no longer seen through: filter and transmit shrink by its opacity.
        const float keep = 1.0f - coverage[i * 4 + 3];
        dst[3] *= keep;
        dst[4] *= keep;
      }
  });
}

}  // namespace npr
