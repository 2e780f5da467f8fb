// Hatching of lit tones, on screen or anchored to world planes (see hatching.h).
#include "npr/hatching.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "npr/row_bands.h"
#include "stroke_raster.h"

namespace npr {
namespace {

constexpr double kPi = 3.14159265358979323846;

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// A family of lines at an angle (degrees counter-clockwise from the image's x axis).
struct Family {
  double sa, ca;  // its sine and cosine
  explicit Family(double degrees) : sa(std::sin(degrees * kPi / 180.0)), ca(std::cos(degrees * kPi / 180.0)) {}
};

// The hatching's two families: along `angle` and, for cross-hatching, at right angles to it.
struct Families {
  Family along, across;
  explicit Families(const HatchStyle& style) : along(style.angle), across(style.angle + 90.0) {}
};

// The coverage of one family of lines at the pixel.
double familyCoverage(const HatchStyle& style, const Family& f, const SurfaceSample& s, int x, int y, double width) {
  const double sa = f.sa, ca = f.ca;
  double h, gradient;  // the phase and its change per pixel
  if (!style.worldAnchored) {
    h = ((x + 0.5) * sa + (y + 0.5) * ca) / style.spacing;
    gradient = 1.0 / style.spacing;
  } else {
    if (!s.hasSteps()) return 0.0;
    const Vec3 m{-sa, ca, 0.0};
    h = dot(s.point.vec(), m) / style.spacing;
    gradient = std::hypot(dot(s.stepRight.vec(), m), dot(s.stepDown.vec(), m)) / style.spacing;
  }
  if (!(gradient > 0) || !std::isfinite(gradient) || !std::isfinite(h)) return 0.0;
  const double distance = std::fabs(h - std::nearbyint(h)) / gradient;
  double c = detail::strokeCoverage(distance, width);
  if (style.worldAnchored) {
    const double apart = 1.0 / gradient, w = std::max(width, 1.0);  // pixels between lines
    c *= std::clamp((apart - 2.0 * w) / (2.0 * w), 0.0, 1.0);
  }
  return c;
}

double coverageOf(const HatchStyle& style, const Families& families, int tones, const SurfaceSample& s, int x, int y) {
  if (s.level == 0 || s.tone == 0 || s.tone >= tones) return 0.0;
  const double width = pixelWidth(style.width, style.units, s.worldPerPixel);
  double c = familyCoverage(style, families.along, s, x, y, width);
  if (style.cross && s.tone == 1) c = std::max(c, familyCoverage(style, families.across, s, x, y, width));
  return c;
}

}  // namespace

double hatchCoverage(const HatchStyle& style, int tones, const SurfaceSample& s, int x, int y) {
  return coverageOf(style, Families(style), tones, s, x, y);
}

void drawHatching(const HatchStyle& style, int tones, const SurfaceImageView& surfaces, const RgbaImageView& image,
                  int top) {
  drawHatching(style, tones, surfaces, std::vector<RgbaImageView>{image}, top, 1);
}

void drawHatching(const HatchStyle& style, int tones, const SurfaceImageView& surfaces,
                  const std::vector<RgbaImageView>& images, int top, int threads) {
  if (auto e = hatchStyleError(style, tones)) throw std::invalid_argument(*e);
  for (const RgbaImageView& image : images)
    if (surfaces.width != image.width || surfaces.height != image.height)
      throw std::invalid_argument("hatching: the surfaces are " + std::to_string(surfaces.width) + "x" +
                                  std::to_string(surfaces.height) + " but the image is " + std::to_string(image.width) +
                                  "x" + std::to_string(image.height));
  if (images.empty() || surfaces.width <= 0 || surfaces.height <= 0) return;
  if (surfaces.samples == nullptr) throw std::invalid_argument("hatching: no samples");
  for (const RgbaImageView& image : images)
    if (image.pixels == nullptr) throw std::invalid_argument("hatching: no pixels");
  // Each pixel's coverage is its own (a gather from its sample): bands of rows are independent.
  const Families families(style);
  forEachRowBand(0, surfaces.height, threads, [&](int, int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < surfaces.width; ++x) {
        const float c = float(coverageOf(style, families, tones, surfaces.at(x, y), x, y + top));
        if (!(c > 0)) continue;
        const std::size_t i = std::size_t(y) * std::size_t(surfaces.width) + std::size_t(x);
        for (const RgbaImageView& image : images) detail::blendPixel(image.pixels + 4 * i, c, style.colour);
      }
  });
}

}  // namespace npr
