#include "npr/frame_record.h"

#include <algorithm>
#include <limits>

#include "npr/stroke_pass.h"

namespace npr {

LevelRecord::LevelRecord(const MediaStyle* style, int width, int height)
    : style_(style),
      width_(width),
      height_(height),
      levels_(int(style->thresholds.size())),
      merged_(std::size_t(width) * std::size_t(height), 0),
      depths_(std::size_t(width) * std::size_t(height) * std::size_t(levels_),
              std::numeric_limits<float>::infinity()) {}

void LevelRecord::record(int x, int y, const CrossingResult& found) {
  const std::size_t i = index(x, y);
  const int level = std::min(found.level, levels_);
  merged_[i] = std::uint8_t(std::max<int>(merged_[i], level));
  float* d = &depths_[i * std::size_t(levels_)];
  for (int k = 0; k < level; ++k) d[k] = std::min(d[k], float(found.firstCrossing[k]));
}

float LevelRecord::depth(int x, int y, int mergedLevel) const {
  if (mergedLevel < 1 || mergedLevel > levels_) return std::numeric_limits<float>::infinity();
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

FrameRecord::FrameRecord(int width, int height)
    : width_(width), height_(height), rgbft_(std::size_t(width) * std::size_t(height) * 5, 0.0f) {}

void FrameRecord::record(const MediaStyle* style, int x, int y, const CrossingResult& found) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_ || style == nullptr) return;
  LevelRecord* r = nullptr;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& existing : records_)
      if (&existing->style() == style) r = existing.get();
    if (r == nullptr) {
      records_.push_back(std::make_unique<LevelRecord>(style, width_, height_));
      r = records_.back().get();
    }
  }
  // Each pixel's centre ray is traced by one thread, so pixels need no lock of their own.
  r->record(x, y, found);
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

bool FrameRecord::applyPass() {
  const std::size_t n = std::size_t(width_) * std::size_t(height_);
  std::vector<float> colour, coverage;
  for (const LevelRecord* r : records()) {
    if (!r->style().strokes) continue;
    if (colour.empty()) {
      // Strokes are drawn over the traced colours as over an opaque picture (what the output
      // file shows without an alpha channel) ...
      colour.resize(n * 4);
      for (std::size_t i = 0; i < n; ++i) {
        for (int c = 0; c < 3; ++c) colour[i * 4 + c] = rgbft_[i * 5 + c];
        colour[i * 4 + 3] = 1.0f;
      }
      // ... and, for the alpha channel, over nothing: the result is each pixel's stroke opacity.
      coverage.assign(n * 4, 0.0f);
    }
    const std::vector<std::uint8_t> levels = r->strokeLevels();
    const LevelMapView map{levels.data(), width_, height_};
    applyStrokePass(map, r->style().strokes->style, RgbaImageView{colour.data(), width_, height_});
    applyStrokePass(map, r->style().strokes->style, RgbaImageView{coverage.data(), width_, height_});
  }
  if (colour.empty()) return false;
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) rgbft_[i * 5 + c] = colour[i * 4 + c];
    // What a stroke covers is no longer seen through: transmit and filter shrink by its opacity.
    const float keep = 1.0f - coverage[i * 4 + 3];
    rgbft_[i * 5 + 3] *= keep;
    rgbft_[i * 5 + 4] *= keep;
  }
  return true;
}

}  // namespace npr
