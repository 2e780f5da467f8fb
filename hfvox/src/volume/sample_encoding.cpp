#include "volume/sample_encoding.h"

#include <cmath>
#include <cstring>

namespace hfvox::volume {

std::uint32_t SampleEncoding::stored(double d) const {
  // As npr::Volume::setDensity stores it.
  if (type_ == npr::SampleType::Float32) {
    const float f = float(d);
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    return bits;
  }
  const double c = std::isnan(d) ? 0.0 : clamped(d);
  return std::uint32_t(std::lround(c * npr::sampleMaxValue(type_)));
}

}  // namespace hfvox::volume
