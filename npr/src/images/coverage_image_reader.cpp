// The image module: brush coverage read with OpenImageIO (see npr/brush_image_file.h).
#include "coverage_image_reader.h"

#include <memory>
#include <stdexcept>

#include <OpenImageIO/imageio.h>

namespace npr::detail {
namespace {

void readCoverage(const std::string& path, int maxSide, int& width, int& height, std::vector<float>& coverage) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    std::string why = OIIO::geterror();
    throw std::runtime_error("\"" + path + "\" is not an image OpenImageIO can read" + (why.empty() ? "" : ": " + why));
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.width > maxSide || spec.height > maxSide)
    throw std::runtime_error("\"" + path + "\" is " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                             " pixels; a brush image may be at most " + std::to_string(maxSide) + " on each side");
  const int n = spec.nchannels;
  std::vector<float> pixels(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(n));
  if (!in->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, pixels.data()))
    throw std::runtime_error("\"" + path + "\": cannot read its pixels: " + in->geterror());
  width = spec.width;
  height = spec.height;
  coverage.resize(std::size_t(width) * std::size_t(height));
  const int alpha = spec.alpha_channel;
  for (std::size_t i = 0; i < coverage.size(); ++i) {
    const float* p = &pixels[i * std::size_t(n)];
    if (alpha >= 0 && alpha < n) coverage[i] = p[alpha];
    else if (n >= 3) coverage[i] = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
    else coverage[i] = p[0];
  }
}

const CoverageImageReader kReader{&readCoverage};

}  // namespace
}  // namespace npr::detail

extern "C" const npr::detail::CoverageImageReader* npr_coverage_image_reader() { return &npr::detail::kReader; }
