#include "npr/stroke_options.h"

#include <cmath>
#include <sstream>

namespace npr {

std::optional<std::string> smokeColourError(const SmokeColour& smoke, const char* block) {
  std::ostringstream m;
  if (!std::isfinite(smoke.opacityScale) || smoke.opacityScale <= 0.0 || smoke.opacityScale > 1e6) {
    m << block << ": opacity_scale " << smoke.opacityScale << " must be > 0 (opacity = 1 - exp(-A T))";
    return m.str();
  }
  const StrokeColour& c = smoke.colour;
  if (!std::isfinite(c.red) || !std::isfinite(c.green) || !std::isfinite(c.blue) || !(c.filter >= 0.0f) ||
      !(c.transmit >= 0.0f) || !(c.filter + c.transmit <= 1.0f)) {
    m << block << ": smoke_colour needs finite components and filter, transmit >= 0 with filter + transmit <= 1";
    return m.str();
  }
  return std::nullopt;
}

std::optional<std::string> strokeOptionsError(const StrokeOptions& options) {
  StrokeLevelStyle look;
  if (options.taper) look.taper = *options.taper;
  if (options.jitter) look.jitter = *options.jitter;
  if (options.brush) look.brush = *options.brush;
  return strokeLookError(look);
}

std::optional<std::string> resolveStrokeLook(const StrokeLevelStyle& entryLook, bool colourGiven,
                                             const StrokeOptions& entry, const StrokeOptions& block,
                                             const SmokeColour& smoke, double threshold, int entryNumber,
                                             StrokeLevelStyle& out) {
  out = entryLook;
  out.taper = entry.taper.value_or(block.taper.value_or(out.taper));
  out.jitter = entry.jitter.value_or(block.jitter.value_or(out.jitter));
  if (entry.brush) out.brush = *entry.brush;
  else if (block.brush) out.brush = *block.brush;
  out.colourFromBackground = entry.colourAuto || block.colourAuto;
  if (!out.colourFromBackground && !colourGiven)
    return "npr_strokes entry " + std::to_string(entryNumber) + ": no colour (give one, or colour auto)";
  if (out.colourFromBackground) {
    if (auto e = smokeColourError(smoke, "npr_strokes")) return e;
    out.colour = smokeLayerColour(smoke, threshold);
  }
  return std::nullopt;
}

}  // namespace npr
