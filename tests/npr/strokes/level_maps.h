#pragma once
// Level maps built by hand for the stroke tests and benchmark: discs, rectangles and a
// steam-like plume, as the patched POV-Ray would record them (one level per pixel, top row first).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "npr/stroke_images.h"

namespace npr::testing {

class LevelMap {
 public:
  LevelMap(int width, int height) : width_(width), height_(height), levels_(std::size_t(width) * height, 0) {}

  int width() const { return width_; }
  int height() const { return height_; }
  std::uint8_t at(int x, int y) const { return levels_[std::size_t(y) * width_ + x]; }
  void set(int x, int y, std::uint8_t level) { levels_[std::size_t(y) * width_ + x] = level; }
  LevelMapView view() const { return {levels_.data(), width_, height_}; }

  // Raises to `level` every pixel whose centre lies within `radius` of (cx, cy).
  LevelMap& disc(double cx, double cy, double radius, std::uint8_t level) {
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
        if (dx * dx + dy * dy <= radius * radius) raise(x, y, level);
      }
    return *this;
  }

  // Raises to `level` the pixels x0..x1, y0..y1 (inclusive, clipped to the map).
  LevelMap& rectangle(int x0, int y0, int x1, int y1, std::uint8_t level) {
    for (int y = std::max(0, y0); y <= std::min(height_ - 1, y1); ++y)
      for (int x = std::max(0, x0); x <= std::min(width_ - 1, x1); ++x) raise(x, y, level);
    return *this;
  }

  // The same map moved by (dx, dy) pixels; what moves in from outside is level 0.
  LevelMap shifted(int dx, int dy) const {
    LevelMap out(width_, height_);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        const int sx = x - dx, sy = y - dy;
        if (sx >= 0 && sx < width_ && sy >= 0 && sy < height_) out.set(x, y, at(sx, sy));
      }
    return out;
  }

 private:
  void raise(int x, int y, std::uint8_t level) {
    std::uint8_t& v = levels_[std::size_t(y) * width_ + x];
    if (v < level) v = level;
  }

  int width_;
  int height_;
  std::vector<std::uint8_t> levels_;
};

// Smooth deterministic value noise in about [-1, 1] (a hashed lattice, cosine-blended).
inline double valueNoise(double x, double y) {
  auto lattice = [](int i, int j) {
    std::uint32_t h = std::uint32_t(i) * 374761393u + std::uint32_t(j) * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return double(h ^ (h >> 16)) / 4294967295.0 * 2.0 - 1.0;
  };
  const int i = int(std::floor(x)), j = int(std::floor(y));
  const double fx = x - i, fy = y - j;
  const double sx = 0.5 - 0.5 * std::cos(fx * 3.14159265358979), sy = 0.5 - 0.5 * std::cos(fy * 3.14159265358979);
  const double a = lattice(i, j) + sx * (lattice(i + 1, j) - lattice(i, j));
  const double b = lattice(i, j + 1) + sx * (lattice(i + 1, j + 1) - lattice(i, j + 1));
  return a + sy * (b - a);
}

// A steam-like plume rising from the bottom centre and wandering sideways, with turbulent
// edges, cut by four thresholds (0.05, 0.2, 0.4, 0.6) into levels 0..4. `phase` moves the
// noise, for a sequence of slightly different frames.
inline LevelMap steamLevelMap(int width, int height, double phase = 0.0) {
  LevelMap map(width, height);
  const double thresholds[4] = {0.05, 0.2, 0.4, 0.6};
  for (int y = 0; y < height; ++y) {
    const double rise = 1.0 - double(y) / height;  // 0 at the bottom, 1 at the top
    const double centre = width * (0.5 + 0.12 * std::sin(rise * 5.0 + phase));
    const double sigma = width * (0.04 + 0.14 * rise);
    for (int x = 0; x < width; ++x) {
      const double u = (x + 0.5 - centre) / sigma;
      const double turbulence = 0.35 * valueNoise(x / 23.0 + phase, y / 23.0) + 0.15 * valueNoise(x / 9.0, y / 9.0 + phase);
      const double density = std::exp(-u * u * (1.0 + turbulence)) * (1.0 - 0.7 * rise) + 0.1 * turbulence;
      std::uint8_t level = 0;
      for (double t : thresholds) if (density >= t) ++level;
      map.set(x, y, level);
    }
  }
  return map;
}

}  // namespace npr::testing
