#include "npr/media_style.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>

#include "media_style_levels.h"
#include "npr/lit_tones.h"

namespace npr {

Rgbft compositeOver(const Rgbft& c, const Rgbft& b) {
  const float f = c.filter, t = c.transmit, opaque = 1.0f - f - t;
  const float grey = (c.red + c.green + c.blue) / 3.0f;
  Rgbft out;
  out.red = opaque * c.red + f * c.red * b.red + t * b.red;
  out.green = opaque * c.green + f * c.green * b.green + t * b.green;
  out.blue = opaque * c.blue + f * c.blue * b.blue + t * b.blue;
  out.filter = f * b.filter;
  out.transmit = (t + f * grey) * b.transmit;
  return out;
}

namespace {

std::string str(double v) { return formatNumber(v); }

StyleProblem entryProblem(const char* block, std::size_t i, const std::string& what) {
  const std::string place = std::string(block) + " entry " + std::to_string(i + 1);
  return StyleProblem{place, place + ": " + what};
}

// Thresholds of one block: finite, above 0 (a density is never below 0, so a level at 0 or below
// would fill its whole container) and strictly increasing. Thresholds are densities as the
// media sees them, not bounded by 1: a float DF3 or an OpenVDB grid may hold larger ones.
template <class Entry>
std::optional<StyleProblem> checkEntries(const std::vector<Entry>& entries, const char* block, const char* entryForm) {
  if (entries.empty()) return StyleProblem{block, std::string(block) + " needs at least one " + entryForm + " entry"};
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double t = entries[i].threshold;
    if (!std::isfinite(t)) return entryProblem(block, i, "threshold " + str(t) + " is not finite");
    if (!(t > 0))
      return entryProblem(block, i, "threshold " + str(t) +
                                        " must be greater than 0: densities are never below 0, so the level would fill "
                                        "its whole container");
    if (i > 0 && !(t > entries[i - 1].threshold))
      return entryProblem(block, i, "threshold " + str(t) + " is not greater than the previous entry's");
  }
  return std::nullopt;
}

// Every band has a colour (its own or `colour auto`) and the smoke settings are usable.
std::optional<StyleProblem> checkThresholdColours(const ThresholdStyle& style) {
  bool anyAuto = style.colourAuto;
  for (std::size_t i = 0; i < style.entries.size(); ++i) {
    const ThresholdEntry& e = style.entries[i];
    anyAuto = anyAuto || e.colourAuto;
    if (!e.colourGiven && !e.colourAuto && !style.colourAuto)
      return entryProblem("npr_threshold", i, "no colour (give one, or colour auto)");
  }
  if (anyAuto)
    if (auto e = smokeColourError(style.smoke, "npr_threshold")) return StyleProblem{"npr_threshold", *e};
  return std::nullopt;
}

std::optional<StyleProblem> checkOutline(const ThresholdStyle& style) {
  if (!style.outline) return std::nullopt;
  const ThresholdOutline& o = *style.outline;
  if (!(o.width > 0))
    return StyleProblem{"npr_threshold outline", "npr_threshold: outline width " + str(o.width) + " must be greater than 0"};
  if (o.units.world && !(o.units.minimum >= 0 && o.units.minimum <= kMaxWorldLinePixels))
    return StyleProblem{"npr_threshold outline", "npr_threshold: outline width minimum " + str(o.units.minimum) +
                                                     " must be from 0 to " + str(kMaxWorldLinePixels) + " pixels"};
  return std::nullopt;
}

}  // namespace

Rgbft thresholdLevelColour(const ThresholdStyle& style, int level) {
  const ThresholdEntry& e = style.entries[std::size_t(level - 1)];
  if (!e.colourAuto && !style.colourAuto) return e.colour;
  const StrokeColour c = smokeLayerColour(style.smoke, e.threshold);
  return Rgbft{c.red, c.green, c.blue, c.filter, c.transmit};
}

std::string MediaStyle::finalize(std::string* place) {
  const std::optional<StyleProblem> p = checkAndMerge();
  if (place != nullptr) *place = p ? p->place : "";
  return p ? p->message : "";
}

std::optional<StyleProblem> MediaStyle::checkAndMerge() {
  thresholds.clear();
  thresholdLevelOf.assign(1, 0);
  strokeLevelOf.assign(1, 0);
  if (!threshold && !strokes) return StyleProblem{"", "media has no npr block"};
  if (castsShadow && !threshold)
    return StyleProblem{"npr_casts_shadow", "npr_casts_shadow needs an npr_threshold block in the same media"};
  if (threshold) {
    if (auto e = checkThresholdLevels(*threshold)) return e;  // auto, gradual (media_style_levels.cpp)
    if (!autoPending())
      if (auto e = checkEntries(threshold->entries, "npr_threshold", "[threshold colour]")) return e;
    if (threshold->crossing.method == CrossingMethod::Sampled && threshold->crossing.samples < 1)
      return StyleProblem{"npr_threshold crossing", "npr_threshold: crossing sampled needs at least 1 sample, not " +
                                                        std::to_string(threshold->crossing.samples)};
    for (const auto& entry : threshold->entries) thresholds.push_back(entry.threshold);
    if (auto e = checkThresholdColours(*threshold)) return e;
    if (auto e = checkOutline(*threshold)) return e;
    if (auto e = litStyleProblem(*threshold)) return e;
    for (std::size_t i = 0; i < threshold->lines.size(); ++i)
      if (auto e = lineStyleProblem(threshold->lines[i], int(i + 1))) return e;
  }
  if (strokes) {
    if (auto e = checkEntries(strokes->entries, "npr_strokes", "[threshold colour width]")) return e;
    strokes->style.levels.clear();
    for (std::size_t i = 0; i < strokes->entries.size(); ++i) {
      const StrokeEntry& entry = strokes->entries[i];
      if (!(entry.look.width > 0))
        return entryProblem("npr_strokes", i, "width " + str(entry.look.width) + " must be greater than 0");
      StrokeLevelStyle look;
      if (auto err = resolveStrokeLook(entry.look, entry.colourGiven, entry.options, strokes->options,
                                       strokes->smoke, entry.threshold, int(i + 1), look))
        return StyleProblem{"npr_strokes entry " + std::to_string(i + 1), *err};
      strokes->style.levels.push_back(look);
      thresholds.push_back(entry.threshold);
    }
    if (auto err = strokeStyleProblem(strokes->style)) return err;
  }
  std::sort(thresholds.begin(), thresholds.end());
  thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());
  if (int(thresholds.size()) > kMaxThresholdLevels)
    return StyleProblem{"", "npr_threshold and npr_strokes have " + std::to_string(thresholds.size()) +
                                " distinct thresholds; at most " + std::to_string(kMaxThresholdLevels) + " are supported"};

  // Merged level m (1-based) reached means every threshold <= thresholds[m-1] is reached, so a
  // block's level is the number of its own thresholds that are <= thresholds[m-1].
  auto levelsOf = [&](auto const& entries) {
    std::vector<int> map(thresholds.size() + 1, 0);
    for (std::size_t m = 1; m <= thresholds.size(); ++m) {
      int count = 0;
      for (const auto& entry : entries) count += entry.threshold <= thresholds[m - 1] ? 1 : 0;
      map[m] = count;
    }
    return map;
  };
  thresholdLevelOf = threshold ? levelsOf(threshold->entries) : std::vector<int>(thresholds.size() + 1, 0);
  strokeLevelOf = strokes ? levelsOf(strokes->entries) : std::vector<int>(thresholds.size() + 1, 0);
  crossing = threshold ? threshold->crossing : CrossingOptions{};
  smoothGapWindow = narrowestGapQuarter();
  crossing.maxWindow = std::max(crossing.maxWindow, blendWindow());
  if (blendsLevels()) crossing.maxTolerance = kBlendMaxTolerance;
  static std::atomic<long> parsed{0};
  sequence = ++parsed;
  return std::nullopt;
}

bool MediaStyle::needsSurfaces() const {
  return threshold && (!threshold->lines.empty() || (threshold->lit && threshold->lit->hatch));
}

bool MediaStyle::needsNormals() const {
  if (!threshold) return false;
  const bool worldHatching = threshold->lit && threshold->lit->hatch && threshold->lit->hatch->worldAnchored;
  return !threshold->lines.empty() || worldHatching;
}

bool MediaStyle::needsCurvature() const {
  if (!threshold) return false;
  for (const LineStyle& l : threshold->lines)
    if (l.suggestive) return true;
  return false;
}

bool MediaStyle::needsPixelScale() const {
  if (threshold && threshold->outline && threshold->outline->units.world) return true;
  if (strokes)
    for (const StrokeEntry& e : strokes->entries)
      if (e.look.units.world) return true;
  return false;
}

StrokeStyle MediaStyle::outlineStrokeStyle() const {
  StrokeStyle s;
  if (!threshold || !threshold->outline) return s;
  const ThresholdOutline& o = *threshold->outline;
  StrokeLevelStyle look;
  look.colour = StrokeColour{o.colour.red, o.colour.green, o.colour.blue, o.colour.filter, o.colour.transmit};
  look.width = o.width;
  look.units = o.units;
  s.levels.assign(threshold->entries.size(), look);
  s.spacing = 1.0;  // a contour point on every row: the outline follows the level boundary
  s.keep = 1.0;
  s.bend = 0.0;
  s.closeBottom = true;
  return s;
}

}  // namespace npr
