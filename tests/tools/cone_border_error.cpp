// cone_border_error: how far a cartoon render of the analytic cone is, on the pixels a level
// border crosses, from the picture of a hard border supersampled without end (each pixel the
// mean of its colours: what `edges smooth` estimates at one ray per pixel).
//
//   cone_border_error IMAGE T1,T2,...,Tn
//
// The scene (tests/povray/scenes/cone_levels.pov, bench/accuracy): an orthographic camera 2.4
// units across a square image, level k (d >= Tk of d = 1 - r) the disc of radius 1 - Tk about
// the image centre, drawn in grey k/n over black, rendered with File_Gamma=1.0. A pixel's
// expected grey is sum_k cov_k / n, cov_k the share of the pixel inside disc k (256 x 256
// sub-samples). Border pixels: those with some cov_k strictly between 0 and 1.
// Prints "BORDER_PIXELS MEAN_ERROR MAX_ERROR" (grey, 0..1, the mean of the three channels).
#include <OpenImageIO/imagebuf.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace OIIO = OIIO_NAMESPACE;

namespace {

constexpr int kSub = 256;

// Share of pixel (px, py) (unit square, y down) inside the circle of radius r (pixels) about c.
double coverage(int px, int py, double c, double r) {
  const double dx = px + 0.5 - c, dy = py + 0.5 - c, d = std::sqrt(dx * dx + dy * dy);
  if (d + 0.7072 <= r) return 1.0;
  if (d - 0.7072 >= r) return 0.0;
  long inside = 0;
  for (int j = 0; j < kSub; ++j)
    for (int i = 0; i < kSub; ++i) {
      const double x = px + (i + 0.5) / kSub - c, y = py + (j + 0.5) / kSub - c;
      inside += x * x + y * y <= r * r ? 1 : 0;
    }
  return double(inside) / (double(kSub) * kSub);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: cone_border_error IMAGE T1,T2,...\n");
    return 2;
  }
  std::vector<double> T;
  std::stringstream list(argv[2]);
  for (std::string item; std::getline(list, item, ',');) T.push_back(std::atof(item.c_str()));
  OIIO::ImageBuf img(argv[1]);
  if (!img.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    std::fprintf(stderr, "cone_border_error: cannot read %s: %s\n", argv[1], img.geterror().c_str());
    return 2;
  }
  const OIIO::ROI roi = img.roi();
  if (roi.width() != roi.height() || roi.nchannels() < 3) {
    std::fprintf(stderr, "cone_border_error: %s is not a square RGB image\n", argv[1]);
    return 2;
  }
  const int size = roi.width(), nc = roi.nchannels();
  std::vector<float> px(std::size_t(size) * size * nc);
  img.get_pixels(roi, OIIO::TypeDesc::FLOAT, px.data());
  const double centre = size / 2.0, pxPerUnit = size / 2.4, n = double(T.size());
  long border = 0;
  double sum = 0, worst = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      double expected = 0;
      bool onBorder = false;
      for (double t : T) {
        const double c = coverage(x, y, centre, (1.0 - t) * pxPerUnit);
        expected += c / n;
        onBorder = onBorder || (c > 0 && c < 1);
      }
      if (!onBorder) continue;
      const float* p = &px[(std::size_t(y) * size + x) * nc];
      const double got = (double(p[0]) + p[1] + p[2]) / 3.0;
      const double e = std::fabs(got - expected);
      ++border;
      sum += e;
      worst = std::max(worst, e);
    }
  std::printf("%ld %.6f %.6f\n", border, border ? sum / double(border) : 0.0, worst);
  return 0;
}
