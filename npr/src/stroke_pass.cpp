#include "npr/stroke_pass.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "stroke_contours.h"
#include "stroke_jitter.h"
#include "stroke_keep.h"
#include "stroke_raster.h"

namespace npr {
namespace {

void requireStyle(const StrokeStyle& style) {
  if (auto error = strokeStyleError(style)) throw std::invalid_argument(*error);
}

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

void requireMap(const LevelMapView& map) {
  if (map.width < 0 || map.height < 0)
    throw std::invalid_argument("stroke pass: level map size " + sizeText(map.width, map.height) + " is negative");
  if (map.levels == nullptr && map.width > 0 && map.height > 0)
    throw std::invalid_argument("stroke pass: level map of " + sizeText(map.width, map.height) + " has no data");
}

void requireImage(const RgbaImageView& image) {
  if (image.width < 0 || image.height < 0)
    throw std::invalid_argument("stroke pass: image size " + sizeText(image.width, image.height) + " is negative");
  if (image.pixels == nullptr && image.width > 0 && image.height > 0)
    throw std::invalid_argument("stroke pass: image of " + sizeText(image.width, image.height) + " has no pixels");
}

// The unit normal of a chord that points away from the region for this side of the contour.
glm::dvec2 outwardNormal(const glm::dvec2& chord, StrokeSide side) {
  const double length = glm::length(chord);
  if (length == 0.0) return glm::dvec2(0.0);
  glm::dvec2 n = glm::dvec2(-chord.y, chord.x) / length;
  switch (side) {
    case StrokeSide::Left: if (n.x > 0.0) n = -n; break;
    case StrokeSide::Right: if (n.x < 0.0) n = -n; break;
    case StrokeSide::Top: if (n.y > 0.0) n = -n; break;     // image y grows downward
    case StrokeSide::Bottom: if (n.y < 0.0) n = -n; break;
  }
  return n;
}

// Thesis Figure 8 c: the straight piece between two contour points becomes a quadratic Bezier
// whose control point is pushed outward by bend * chord (chords capped at 2 * spacing).
Stroke bentStroke(const detail::ContourPiece& piece, int level, const StrokeStyle& style) {
  const glm::dvec2 from(piece.from.x, piece.from.y);
  const glm::dvec2 to(piece.to.x, piece.to.y);
  const glm::dvec2 chord = to - from;
  const double offset = style.bend * std::min(glm::length(chord), 2.0 * style.spacing);
  const glm::dvec2 control = 0.5 * (from + to) + offset * outwardNormal(chord, piece.side);
  Stroke s;
  s.level = level;
  s.side = piece.side;
  s.start = piece.from;
  s.control = {control.x, control.y};
  s.end = piece.to;
  s.width = style.levels[std::size_t(level - 1)].width;
  s.key = detail::contourKey(piece);
  return s;
}

bool finite(const StrokePoint& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

std::vector<Stroke> extractStrokes(const LevelMapView& levels, const StrokeStyle& style) {
  requireStyle(style);
  requireMap(levels);
  std::vector<Stroke> strokes;
  if (levels.width == 0 || levels.height == 0) return strokes;
  detail::StrokeKeepChooser chooser(style);
  const int n = int(style.levels.size());
  for (int k = 1; k <= n; ++k) {
    const double jitter = style.levels[std::size_t(k - 1)].jitter;
    std::uint64_t index = 0;
    for (const auto& piece : detail::levelContourPieces(levels, k, strokeRowSpacing(style, k), style.closeBottom)) {
      Stroke s = bentStroke(piece, k, style);
      s.kept = chooser.keep(k, s.key);
      if (jitter > 0.0) s = detail::jitteredStroke(s, jitter, style.seed, style.coherent ? s.key : index);
      ++index;
      strokes.push_back(s);
    }
  }
  return strokes;
}

void drawStrokes(const std::vector<Stroke>& strokes, const StrokeStyle& style, const RgbaImageView& image,
                 const BackgroundView& background) {
  requireStyle(style);
  requireImage(image);
  if (background.rgbft != nullptr && (background.width != image.width || background.height != image.height))
    throw std::invalid_argument("drawStrokes: the background is " + sizeText(background.width, background.height) +
                                " but the image is " + sizeText(image.width, image.height));
  const int n = int(style.levels.size());
  for (const Stroke& s : strokes) {
    if (s.level < 1 || s.level > n)
      throw std::invalid_argument("drawStrokes: a stroke of level " + std::to_string(s.level) +
                                  " but the style has " + std::to_string(n) + " levels");
    if (!finite(s.start) || !finite(s.control) || !finite(s.end) || !std::isfinite(s.width) || s.width < 0.0f)
      throw std::invalid_argument("drawStrokes: a stroke of level " + std::to_string(s.level) +
                                  " has a non-finite point or a bad width");
  }
  if (image.width == 0 || image.height == 0) return;
  detail::LevelCoverage coverage(image.width, image.height);
  for (int k = 1; k <= n; ++k) {
    const StrokeLevelStyle& look = style.levels[std::size_t(k - 1)];
    bool any = false;
    for (const Stroke& s : strokes) {
      if (s.level != k || !s.kept) continue;
      // Ink is drawn at the level's width where the curve's radius is the row spacing.
      coverage.add(s, look, style.spacing, style.seed);
      any = true;
    }
    if (any) coverage.compositeInto(image, look.colour, look.colourFromBackground, background);
  }
}

std::vector<Stroke> applyStrokePass(const LevelMapView& levels, const StrokeStyle& style, const RgbaImageView& image,
                                    const BackgroundView& background) {
  requireImage(image);
  if (image.width != levels.width || image.height != levels.height)
    throw std::invalid_argument("stroke pass: the image is " + sizeText(image.width, image.height) +
                                " but the level map is " + sizeText(levels.width, levels.height));
  std::vector<Stroke> strokes = extractStrokes(levels, style);
  drawStrokes(strokes, style, image, background);
  return strokes;
}

}  // namespace npr
