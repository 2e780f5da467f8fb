#include "npr/smoke_colour.h"

#include <algorithm>
#include <cmath>

#include "npr/media_style.h"

namespace npr {

double smokeOpacity(double opacityScale, double density) {
  return -std::expm1(-opacityScale * std::max(0.0, density));
}

StrokeColour smokeLayerColour(const SmokeColour& smoke, double density) {
  const float a = float(smokeOpacity(smoke.opacityScale, density));
  StrokeColour layer = smoke.colour;
  layer.filter = a * smoke.colour.filter;
  layer.transmit = 1.0f - a * (1.0f - smoke.colour.transmit);
  return layer;
}

StrokeColour layerOver(const StrokeColour& layer, const float behind[5]) {
  const Rgbft l{layer.red, layer.green, layer.blue, layer.filter, layer.transmit};
  const Rgbft b{behind[0], behind[1], behind[2], behind[3], behind[4]};
  const Rgbft out = compositeOver(l, b);
  return StrokeColour{out.red, out.green, out.blue, out.filter, out.transmit};
}

}  // namespace npr
