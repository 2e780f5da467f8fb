// What a media's npr blocks say (`npr_threshold { ... }`, `npr_strokes { ... }` inside
// `media { }`), as plain data the POV-Ray parser fills in and the renderer reads.
//
// Both blocks list density thresholds. One ray query finds the crossings of all of them at
// once: MediaStyle::finalize() merges the two lists into one strictly increasing list and
// remembers, for each block, which merged index each of its levels is.
#ifndef NPR_MEDIA_STYLE_H
#define NPR_MEDIA_STYLE_H

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "npr/auto_thresholds.h"
#include "npr/smoke_colour.h"
#include "npr/stroke_options.h"
#include "npr/lit_style.h"
#include "npr/stroke_style.h"
#include "npr/style_problem.h"
#include "npr/threshold_crossings.h"

namespace npr {

// A colour as POV-Ray gives it: rgb plus filter and transmit (0 = opaque).
struct Rgbft {
  float red = 0, green = 0, blue = 0, filter = 0, transmit = 0;
};

// The colour `level` puts over what lies behind it, the way POV-Ray composites a surface
// colour with filter f and transmit t over the colour B seen through it:
//   rgb      = (1 - f - t) c + f c B + t B            (per channel)
//   transmit = (t + f grey(c)) B.transmit,  filter = f B.filter
// so f = t = 0 hides B, t = 1 shows B unchanged, f = 1 tints B by c.
Rgbft compositeOver(const Rgbft& level, const Rgbft& behind);

struct ThresholdEntry {
  double threshold = 0;
  Rgbft colour;
  bool colourAuto = false;   // [T colour auto]
  bool colourGiven = true;   // false: [T] alone, for a block with `colour auto`
  std::optional<Rgbft> shadow;  // `shadow C`: the level's shadow tone (lit blocks only)
};

// An outline drawn where the cartoon level changes (npr_threshold's `outline C width W`): the
// boundaries of every level region, drawn by the stroke pass as straight anti-aliased lines.
struct ThresholdOutline {
  Rgbft colour;
  float width = 1.0f;  // pixels (or world units with units.world), > 0
  WidthUnits units;
};

// How a level border is drawn: a step at the pixel's centre ray (hard, the thesis's look) or
// the share of the pixel each level covers (smooth; level_blend.h).
enum class EdgeMode { Hard, Smooth };

// npr_threshold's `auto N [method M] [colours C1, ..., Cm]`: N thresholds chosen from the
// density before tracing (auto_thresholds.h), coloured along the given colours.
struct AutoLevels {
  int count = 0;
  AutoMethod method = AutoMethod::Volume;
  std::vector<Rgbft> colours;  // none: rgb 0.25 to rgb 1; one: every level; more: a ramp through them
  bool chosen = false;         // the entries hold the chosen thresholds
  std::string where;           // "scene.pov line 12": the block, for the messages
};

// npr_threshold { [T1 colour1] ... [Tn colourn]  crossing exact | crossing sampled N
//                 outline C width W  edges hard|smooth  gradual W  auto N ... }
struct ThresholdStyle {
  std::vector<ThresholdEntry> entries;  // strictly increasing thresholds
  CrossingOptions crossing;             // exact (default) or sampled N
  std::optional<ThresholdOutline> outline;
  EdgeMode edges = EdgeMode::Hard;
  double gradual = 0;                   // density width of each level's colour ramp
  std::optional<AutoLevels> automatic;  // entries chosen before tracing
  bool colourAuto = false;  // `colour auto`: every band is the smoke's layer over what is behind
  SmokeColour smoke;        // smoke_colour, opacity_scale
  std::optional<LitStyle> lit;  // `lit { }`: light and shadow tones (npr/lit_tones.h)
  std::vector<LineStyle> lines;  // `lines { }` blocks: silhouettes, suggestive contours (npr/ink_lines.h)
};

// The colour band `level` (1-based) lays over what is behind it: its entry's colour, or with
// `colour auto` the smoke's layer at the entry's threshold (npr::smokeLayerColour).
Rgbft thresholdLevelColour(const ThresholdStyle& style, int level);

struct StrokeEntry {
  double threshold = 0;
  StrokeLevelStyle look;     // colour and width of level k's strokes
  bool colourGiven = true;   // false: no colour in the entry (the block has `colour auto`)
  StrokeOptions options;     // the entry's own taper, jitter, brush, colour auto
};

// npr_strokes { [T1 colour1 width w1] ... spacing S keep K seed N }
struct StrokeMediaStyle {
  std::vector<StrokeEntry> entries;  // strictly increasing thresholds
  StrokeStyle style;                 // spacing, keep, seed, ...; levels filled by finalize()
  StrokeOptions options;             // the block's taper, jitter, brush, colour auto
  SmokeColour smoke;                 // smoke_colour, opacity_scale
};

// How exactly blended levels need a ray's maximum density in the style's windows: an error
// of 1e-4 moves a border pixel's share by 1e-4 / (its density change across the pixel), below
// an 8-bit step for the borders measured (the cone's error was the same as with 1e-6), and
// lets the search skip more blocks.
constexpr double kBlendMaxTolerance = 1e-4;
// A pixel spread with no known bound (MediaStyle::smoothWindow).
constexpr double kUnboundedSpread = std::numeric_limits<double>::infinity();

struct MediaStyle {
  std::optional<ThresholdStyle> threshold;
  std::optional<StrokeMediaStyle> strokes;
  // `npr_casts_shadow on` (media level): shadow rays crossing the threshold block's shadow
  // level are blocked, so other objects get the cartoon's flat shadow.
  bool castsShadow = false;

  // Filled by finalize():
  std::vector<double> thresholds;       // all thresholds of both blocks, strictly increasing
  std::vector<int> thresholdLevelOf;    // merged level m (1-based, index m) -> npr_threshold level
  std::vector<int> strokeLevelOf;       // merged level m -> npr_strokes level
  CrossingOptions crossing;             // the threshold block's, else exact
  double smoothGapWindow = 0;           // smooth edges: narrowestGapQuarter(), else 0
  // Order of finalize() calls in this process: the frame pass draws styles in parse order, so
  // overlapping strokes of two media stack the same way in every run.
  long sequence = 0;

  // Checks both blocks (at least one entry each, finite thresholds above 0 and strictly
  // increasing, at most kMaxThresholdLevels in all, stroke widths > 0, spacing >= 1, keep in
  // [0,1], ...) and builds the merged list. Returns "" when usable, else a message naming the
  // block, entry and value; `place`, when given, receives where the problem lies
  // (StyleProblem::place, "" when usable or when it is the media's as a whole).
  std::string finalize(std::string* place = nullptr);

  // npr_threshold's smooth edges and gradual levels (media_style_levels.cpp): the colours
  // blend levels, from each ray's maximum density, which the search finds exactly within
  // blendWindow() of a threshold (CrossingOptions::maxWindow, as blendCrossing() sets it): half
  // the gradual width, plus for smooth edges smoothWindow(), the smaller of
  //   - the widest spread the ray's pixels can have (`spreadBound`, density_lipschitz.h): a
  //     maximum outside every window then gives each level a share of 0 or 1 (level_blend.h);
  //   - a quarter of the narrowest gap between thresholds (from 0 to the first included),
  //     within which most pixels' own spread stays (steeper ones refine their maximum near the
  //     highest density found).
  bool blendsLevels() const { return threshold && (threshold->edges == EdgeMode::Smooth || threshold->gradual > 0); }
  double blendWindow(double spreadBound = kUnboundedSpread) const;
  double smoothWindow(double spreadBound = kUnboundedSpread) const;
  double narrowestGapQuarter() const;
  CrossingOptions blendCrossing(double spreadBound = kUnboundedSpread) const;
  // An `auto` block whose thresholds are still to be chosen.
  bool autoPending() const { return threshold && threshold->automatic && !threshold->automatic->chosen; }
  // Gives an `auto` block its thresholds: entries coloured along its colours, then finalize()
  // again (keeping the sequence). Returns "" or the message of the first check that fails.
  std::string chooseAutoThresholds(const std::vector<double>& chosen);

  // The npr_threshold level for a merged level reached (0 = none).
  int thresholdLevel(int mergedLevel) const { return thresholdLevelOf.at(mergedLevel); }
  int strokeLevel(int mergedLevel) const { return strokeLevelOf.at(mergedLevel); }

  // Some stroke level has `colour auto`: centre rays record the colour behind the media.
  bool strokesNeedBackground() const { return strokes.has_value() && usesBackground(strokes->style); }

  // Pen and ink: centre rays record their visible level surface (npr/surface_sample.h) for
  // lines or hatching, with its radial curvature for suggestive contours; and the pixel's size
  // along the ray (npr/world_width.h) for strokes or an outline with world widths.
  bool needsSurfaces() const;
  // The surface's normal (and its tangent steps): lines need it, and hatching on world planes;
  // hatching fixed to the screen reads only a sample's level, tone and pixel size.
  bool needsNormals() const;
  bool needsCurvature() const;
  bool needsPixelScale() const;
  // The camera rays of a pixel's neighbours are needed (npr/pixel_footprint.h): for smooth edges,
  // pen and ink's surfaces and world widths.
  bool needsFootprint() const {
    return (threshold && threshold->edges == EdgeMode::Smooth) || needsSurfaces() || needsPixelScale();
  }

  // The frame pass has work: strokes, an outline of the cartoon levels, lines or hatching.
  bool needsFramePass() const {
    return strokes.has_value() || (threshold && threshold->outline) || needsSurfaces();
  }
  // The outline as a stroke style: every level's contour, all kept, straight, closed.
  StrokeStyle outlineStrokeStyle() const;

 private:
  std::optional<StyleProblem> checkAndMerge();
};

}  // namespace npr

#endif
