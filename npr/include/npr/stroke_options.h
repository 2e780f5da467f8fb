#pragma once
// The look of npr_strokes levels beyond colour and width, as the scene says it: for the whole
// block and for single entries. An entry's own setting wins over the block's; what neither
// says keeps StrokeLevelStyle's default. `colour auto` in the block makes every level auto.

#include <optional>
#include <string>

#include "npr/smoke_colour.h"
#include "npr/stroke_style.h"

namespace npr {

struct StrokeOptions {
  std::optional<double> taper;
  std::optional<double> jitter;
  std::optional<StrokeBrush> brush;
  bool colourAuto = false;  // `colour auto`
};

// One level's look from its entry (colour given or not, width, options), the block's options
// and the block's smoke settings at the entry's threshold. Returns a message naming the
// entry when the level has no colour (none given, no `colour auto`) or a bad smoke setting.
std::optional<std::string> resolveStrokeLook(const StrokeLevelStyle& entryLook, bool colourGiven,
                                             const StrokeOptions& entry, const StrokeOptions& block,
                                             const SmokeColour& smoke, double threshold, int entryNumber,
                                             StrokeLevelStyle& out);

// The first thing wrong with the options' taper, jitter or brush ("taper 1.5 must be ...").
std::optional<std::string> strokeOptionsError(const StrokeOptions& options);

// The first thing wrong with smoke settings ("BLOCK: opacity_scale A must be > 0", ...).
std::optional<std::string> smokeColourError(const SmokeColour& smoke, const char* block);

}  // namespace npr
