// level_error: how far a cartoon render's level image is from a reference, as a user sees it.
//
//   level_error LEVELS TEST.png REF.png
//   level_error LEVELS TEST.png --cone T1,T2,...
//   level_error LEVELS TEST.png --cone-borders T1,T2,...
//
// A pixel's level is read from its colour: grey g (r = g = b) is level round(g LEVELS / 255)
// (the accuracy scenes draw level k in grey k/LEVELS with File_Gamma=1.0), anything else (the
// blue background) is level 0. The reference is a second render or, with --cone, the closed
// form of bench/accuracy/cone_accuracy.pov: level k is the disc of radius 1 - Tk (scene units)
// around the image centre, 2.4 units across the image.
//
// Prints one line: "differing_share max_displacement_px disc_radius_error_px", where
//   differing_share       share of pixels whose level differs from the reference's;
//   max_displacement_px   the largest level-boundary displacement: for each level k, the
//                         Hausdorff distance (in pixels) between the regions {level >= k} of
//                         the two images, from a Euclidean distance transform of each region;
//                         a level present in one image and absent in the other counts as the
//                         image diagonal;
//   disc_radius_error_px  (--cone only, else "-") the largest |r - (1 - Tk)| in pixels, r being
//                         each level's radius from its pixel count (as tests/povray's cone test).
// With --cone-borders it prints "off_border differing" instead: how many pixels differ from the
// closed form although no level's border circle passes through them (their square lies wholly
// inside or outside every disc), and how many differ in all.
#include <OpenImageIO/imagebuf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace OIIO = OIIO_NAMESPACE;

namespace {

struct LevelImage {
  int width = 0, height = 0;
  std::vector<int> level;  // row-major
};

bool readLevels(const char* path, int levels, LevelImage& out) {
  OIIO::ImageBuf img(path);
  if (!img.read(0, 0, true, OIIO::TypeDesc::UINT8)) {
    std::fprintf(stderr, "level_error: cannot read %s: %s\n", path, img.geterror().c_str());
    return false;
  }
  const OIIO::ROI roi = img.roi();
  const int nc = roi.nchannels();
  std::vector<unsigned char> px(std::size_t(roi.width()) * roi.height() * nc);
  img.get_pixels(roi, OIIO::TypeDesc::UINT8, px.data());
  out.width = roi.width();
  out.height = roi.height();
  out.level.assign(std::size_t(out.width) * out.height, 0);
  for (std::size_t i = 0; i < out.level.size(); ++i) {
    const unsigned char* p = &px[i * nc];
    if (nc >= 3 && (p[0] != p[1] || p[1] != p[2])) continue;  // not grey: background
    const int k = int(std::lround(p[0] * levels / 255.0));
    if (std::abs(p[0] - k * 255.0 / levels) > 2.0) {
      std::fprintf(stderr, "level_error: %s: grey %d at pixel %zu is no level colour of %d levels\n", path, p[0], i, levels);
      return false;
    }
    out.level[i] = k;
  }
  return true;
}

// Squared distance transform of one row/column (Felzenszwalb and Huttenlocher's lower envelope
// of parabolas): d[q] = min_p (q - p)^2 + f[p].
void distance1d(const std::vector<double>& f, std::vector<double>& d) {
  const int n = int(f.size());
  std::vector<int> v(n);
  std::vector<double> z(n + 1);
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s;
    while (true) {
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
      if (s <= z[k] && k > 0) --k; else break;
    }
    if (s <= z[k]) {  // k == 0 and the new parabola is below everywhere
      v[0] = q;
      z[1] = std::numeric_limits<double>::infinity();
      continue;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  d.resize(n);
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = (q - v[k]) * double(q - v[k]) + f[v[k]];
  }
}

// Euclidean distance (pixels) from every pixel to the nearest pixel of `inside`.
std::vector<double> distanceTo(const std::vector<char>& inside, int w, int h) {
  const double big = 1e20;
  std::vector<double> g(inside.size());
  for (std::size_t i = 0; i < inside.size(); ++i) g[i] = inside[i] ? 0.0 : big;
  std::vector<double> f, d;
  for (int x = 0; x < w; ++x) {
    f.resize(h);
    for (int y = 0; y < h; ++y) f[y] = g[std::size_t(y) * w + x];
    distance1d(f, d);
    for (int y = 0; y < h; ++y) g[std::size_t(y) * w + x] = d[y];
  }
  for (int y = 0; y < h; ++y) {
    f.assign(g.begin() + std::size_t(y) * w, g.begin() + std::size_t(y + 1) * w);
    distance1d(f, d);
    for (int x = 0; x < w; ++x) g[std::size_t(y) * w + x] = std::sqrt(d[x]);
  }
  return g;
}

// Hausdorff distance between the regions {level >= k} of a and b, in pixels.
double regionDisplacement(const LevelImage& a, const LevelImage& b, int k) {
  std::vector<char> ra(a.level.size()), rb(b.level.size());
  bool anyA = false, anyB = false;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    ra[i] = a.level[i] >= k;
    rb[i] = b.level[i] >= k;
    anyA |= bool(ra[i]);
    anyB |= bool(rb[i]);
  }
  if (!anyA && !anyB) return 0;
  if (anyA != anyB) return std::hypot(a.width, a.height);
  const std::vector<double> toA = distanceTo(ra, a.width, a.height), toB = distanceTo(rb, a.width, a.height);
  double worst = 0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    if (ra[i] && !rb[i]) worst = std::max(worst, toB[i]);
    if (rb[i] && !ra[i]) worst = std::max(worst, toA[i]);
  }
  return worst;
}

// The differing pixels of the cone's level image that no border circle (radius 1 - Tk, scene
// units, 2.4 across the image) passes through.
std::size_t differingOffBorder(const LevelImage& test, const LevelImage& ref, const std::vector<double>& thresholds) {
  const double pxPerUnit = test.width / 2.4;
  std::size_t count = 0;
  for (int y = 0; y < test.height; ++y)
    for (int x = 0; x < test.width; ++x) {
      const std::size_t i = std::size_t(y) * test.width + x;
      if (test.level[i] == ref.level[i]) continue;
      // the pixel's square, relative to the image centre, in scene units
      const double x0 = (x - test.width / 2.0) / pxPerUnit, x1 = x0 + 1 / pxPerUnit;
      const double y0 = (y - test.height / 2.0) / pxPerUnit, y1 = y0 + 1 / pxPerUnit;
      const double nx = x0 > 0 ? x0 : (x1 < 0 ? -x1 : 0), ny = y0 > 0 ? y0 : (y1 < 0 ? -y1 : 0);
      const double near = std::hypot(nx, ny);
      const double far = std::hypot(std::max(std::fabs(x0), std::fabs(x1)), std::max(std::fabs(y0), std::fabs(y1)));
      bool onBorder = false;
      for (double T : thresholds) onBorder |= near <= 1 - T && 1 - T <= far;
      count += !onBorder;
    }
  return count;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: level_error LEVELS TEST.png REF.png | level_error LEVELS TEST.png --cone[-borders] T1,T2,...\n");
    return 2;
  }
  const int levels = std::atoi(argv[1]);
  if (levels < 1 || levels > 32) {
    std::fprintf(stderr, "level_error: LEVELS must be 1..32, got '%s'\n", argv[1]);
    return 2;
  }
  LevelImage test, ref;
  if (!readLevels(argv[2], levels, test)) return 1;
  const bool borders = std::string(argv[3]) == "--cone-borders";
  const bool cone = borders || std::string(argv[3]) == "--cone";
  std::vector<double> thresholds;
  if (cone) {
    if (argc != 5) {
      std::fprintf(stderr, "level_error: %s needs the thresholds T1,T2,...\n", argv[3]);
      return 2;
    }
    std::stringstream in(argv[4]);
    std::string item;
    while (std::getline(in, item, ',')) thresholds.push_back(std::atof(item.c_str()));
    if (int(thresholds.size()) != levels) {
      std::fprintf(stderr, "level_error: %zu thresholds for %d levels\n", thresholds.size(), levels);
      return 2;
    }
    ref.width = test.width;
    ref.height = test.height;
    ref.level.assign(test.level.size(), 0);
    const double pxPerUnit = test.width / 2.4;
    for (int y = 0; y < test.height; ++y)
      for (int x = 0; x < test.width; ++x) {
        const double r = std::hypot((x + 0.5 - test.width / 2.0) / pxPerUnit, (y + 0.5 - test.height / 2.0) / pxPerUnit);
        int k = 0;
        while (k < levels && r <= 1 - thresholds[k]) ++k;
        ref.level[std::size_t(y) * test.width + x] = k;
      }
  } else {
    if (argc != 4) {
      std::fprintf(stderr, "usage: level_error LEVELS TEST.png REF.png\n");
      return 2;
    }
    if (!readLevels(argv[3], levels, ref)) return 1;
    if (ref.width != test.width || ref.height != test.height) {
      std::fprintf(stderr, "level_error: %s is %dx%d but %s is %dx%d\n", argv[2], test.width, test.height, argv[3],
                   ref.width, ref.height);
      return 1;
    }
  }
  std::size_t differing = 0;
  for (std::size_t i = 0; i < test.level.size(); ++i) differing += test.level[i] != ref.level[i];
  if (borders) {
    std::printf("%zu %zu\n", differingOffBorder(test, ref, thresholds), differing);
    return 0;
  }
  double displacement = 0;
  for (int k = 1; k <= levels; ++k) displacement = std::max(displacement, regionDisplacement(test, ref, k));
  std::printf("%.6f %.3f ", double(differing) / double(test.level.size()), displacement);
  if (cone) {
    const double pxPerUnit = test.width / 2.4;
    double worst = 0;
    for (int k = 1; k <= levels; ++k) {
      const double count = double(std::count_if(test.level.begin(), test.level.end(), [k](int l) { return l >= k; }));
      const double r = std::sqrt(count / M_PI) / pxPerUnit;
      worst = std::max(worst, std::abs(r - (1 - thresholds[k - 1])) * pxPerUnit);
    }
    std::printf("%.3f\n", worst);
  } else {
    std::printf("-\n");
  }
  return 0;
}
