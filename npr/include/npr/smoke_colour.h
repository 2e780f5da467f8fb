#pragma once
// `colour auto` (thesis chapter 7: "calculate a color of smoke from the density and the color of
// the background object"): a level is drawn as a layer of the smoke's own colour whose opacity
// grows with the level's density, laid over whatever the pixel's ray sees behind the smoke.
// npr_threshold bands and npr_strokes both take their auto colour from smokeLayerColour.

#include "npr/stroke_style.h"

namespace npr {

// The block settings `smoke_colour C` and `opacity_scale A`.
struct SmokeColour {
  StrokeColour colour{1.0f, 1.0f, 1.0f, 0.0f, 0.0f};  // white by default
  double opacityScale = 3.0;                          // A > 0
};

// Opacity of the layer at density T: 1 - exp(-A T) (Beer-Lambert with A = extinction times
// path length, so it rises from 0 and saturates at 1 as the density grows).
double smokeOpacity(double opacityScale, double density);

// The smoke colour as a layer of opacity a = smokeOpacity(A, T): POV-Ray's rgbft with
//   filter = a f,  transmit = 1 - a (1 - t)     (f, t: the smoke colour's own),
// so that laid over a colour B it gives  a (1 - f - t) C + a f C B + (1 - a + a t) B:
// a B-free share a (1 - f - t) of the smoke colour and the rest of B.
StrokeColour smokeLayerColour(const SmokeColour& smoke, double density);

// The layer laid over the colour behind it (POV-Ray's rgbft, 5 floats), by POV-Ray's rule
// (npr::compositeOver): the opaque colour a pixel of `colour auto` shows.
StrokeColour layerOver(const StrokeColour& layer, const float behindRgbft[5]);

}  // namespace npr
