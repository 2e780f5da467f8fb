// What the npr media of one frame leave behind for the pass that runs after all pixels are
// traced: for each media style, the level each pixel's centre ray reached (its level map) and
// the depth of each level's first crossing, for pen and ink the sample of the visible level
// surface and the pixel's size along the ray (only for styles that ask); and a copy of the
// traced image the pass draws into.
//
// Tracing threads record concurrently (each pixel's centre ray is traced by one thread); the
// pass runs once after all of them, its pen and ink split by rows among threads so that each
// pixel is computed by one of them from read-only records: its result does not depend on the
// thread count.
#ifndef NPR_FRAME_RECORD_H
#define NPR_FRAME_RECORD_H

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <functional>

#include "npr/ink_lines.h"
#include "npr/media_style.h"
#include "npr/stroke_images.h"
#include "npr/surface_sample.h"
#include "npr/threshold_crossings.h"
#include "npr/world_width.h"
#include "npr/zeroed_array.h"

namespace npr {

// One style's record: merged levels (MediaStyle::thresholds) per pixel, top row first.
class LevelRecord {
 public:
  LevelRecord(const MediaStyle* style, int width, int height);
  const MediaStyle& style() const { return *style_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // The deepest merged level a pixel reached and the first-crossing depths of its levels
  // (+infinity where not reached). A pixel recorded twice (its ray crossed two containers of
  // the same style) keeps the deeper level and the nearer depths.
  void record(int x, int y, const CrossingResult& found);
  int mergedLevel(int x, int y) const { return merged_[index(x, y)]; }
  float depth(int x, int y, int mergedLevel) const;
  // The level map of npr_strokes levels (0 = none), for the stroke pass.
  std::vector<std::uint8_t> strokeLevels() const;
  // The level map of npr_threshold levels (0 = none).
  std::vector<std::uint8_t> thresholdLevels() const;
  // `colour auto`: the colour behind the media at a pixel (POV-Ray's rgbft), kept only for
  // styles whose strokes need it; a pixel recorded twice keeps the last (the nearer container).
  void recordBackground(int x, int y, const float rgbft[5]);
  bool hasBackground(int x, int y) const { return !backgroundSet_.empty() && backgroundSet_[index(x, y)] != 0; }
  const float* background(int x, int y) const { return &background_[index(x, y) * 5]; }

  // Pen and ink (styles with needsSurfaces()): the sample of the level surface the pixel shows;
  // a pixel recorded twice keeps the sample of the deeper level, of the nearer one at equal levels.
  // The pass draws a pixel's sample where its levels were recorded too (record()).
  void recordSurface(int x, int y, const SurfaceSample& sample);
  SurfaceImageView surfaces() const { return SurfaceImageView{surfaces_.empty() ? nullptr : surfaces_.data(), width_, height_}; }
  // World widths (styles with needsPixelScale()): the pixel's size along its centre ray.
  void recordScale(int x, int y, const PixelScale& scale);
  // The pixel size at the first crossing of merged level `mergedLevel` near image point (px, py)
  // (image coordinates): the smallest among the up to four pixels whose centres surround the
  // point that reached the level; NaN where none did or no scale was recorded.
  double worldPerPixelNear(double px, double py, int mergedLevel) const;

 private:
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width_) + std::size_t(x); }
  const MediaStyle* style_;
  int width_, height_, levels_;
  std::vector<std::uint8_t> merged_;
  ZeroedArray<float> depths_;  // levels_ per pixel, those below merged_ set (the others: +infinity)
  std::vector<float> background_;            // 5 per pixel, only when the style needs it
  std::vector<std::uint8_t> backgroundSet_;  // 1 where background_ was recorded
  ZeroedArray<SurfaceSample> surfaces_;      // only when the style needs them (level 0: none)
  std::vector<PixelScale> scales_;           // only when the style needs them (a = NaN: none)
};

class FrameRecord {
 public:
  FrameRecord(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  // Thread-safe. Pixels outside the frame are ignored.
  void record(const MediaStyle* style, int x, int y, const CrossingResult& found);
  // Thread-safe: the colour behind a media of a style whose strokes have `colour auto`.
  void recordBackground(const MediaStyle* style, int x, int y, const float rgbft[5]);
  // Thread-safe: pen and ink's records (LevelRecord::recordSurface, recordScale).
  void recordSurface(const MediaStyle* style, int x, int y, const SurfaceSample& sample);
  void recordScale(const MediaStyle* style, int x, int y, const PixelScale& scale);

  // Thread-safe: a traced block of pixels, POV-Ray's RGBFT floats, 5 per pixel, rows left..right
  // from top to bottom (inclusive bounds).
  void storePixels(int left, int top, int right, int bottom, const float* rgbft);
  const std::vector<float>& pixels() const { return rgbft_; }

  // The records, in the order their styles were first parsed (MediaStyle::sequence).
  std::vector<const LevelRecord*> records() const;

  // The visible surface point of each pixel, row-major (npr/visible_points.h): the nearest
  // sample among the styles that keep surfaces; empty when no style does.
  std::vector<std::optional<Vec3>> visiblePoints() const;

  // After all pixels are traced: draws every style's hatching, lines, level outline and strokes
  // (in that order) into the stored image. Returns true when any style has one (the image may
  // then have changed). Hatching and lines split their rows among `threads` (the renderer's),
  // strokes and outlines only their conversions; the picture is the same at any count.
  bool applyPass(int threads = 1);
  // The rows applyPass changed, first and last (inclusive); -1, -1 when none.
  int changedTop() const { return changedTop_; }
  int changedBottom() const { return changedBottom_; }

 private:
  int width_, height_;
  mutable std::mutex mutex_;
  LevelRecord* recordOf(const MediaStyle* style);
  std::vector<float> backgroundIn(const LevelRecord& record, const StrokeStyle& style, int left, int top, int w,
                                  int h) const;
  // Converts the rectangle to RGBA over an opaque picture and over nothing, lets `draw` draw into
  // both, and stores the result (colours, and filter and transmit shrunk by the drawn opacity).
  using Draw = std::function<void(const RgbaImageView& colour, const RgbaImageView& coverage)>;
  // The conversions split their rows among `threads`.
  void drawOver(int left, int top, int w, int h, const Draw& draw, int threads);
  bool inkPass(const LevelRecord& record, int threads);
  void strokePass(const LevelRecord& record, const StrokeStyle& style, const std::vector<std::uint8_t>& levels,
                  const std::vector<int>& mergedOf, int threads);
  std::vector<std::unique_ptr<LevelRecord>> records_;
  std::vector<float> rgbft_;
  int changedTop_ = -1, changedBottom_ = -1;
};

}  // namespace npr

#endif
