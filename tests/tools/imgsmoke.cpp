// imgsmoke: checks `colour auto` in a render against the render of what lies behind the smoke.
// Every pixel that differs from the background B must be B + f (S - B): the smoke colour S
// laid over B with one opacity f in all three channels, f at most the opacity of the densest
// level, 1 - exp(-A T_max). Prints the counts and, by image half, the mean stroke colour.
//   imgsmoke RENDER BACKGROUND S_R S_G S_B A T_MAX
// Exit 0 when 99% of the stroke pixels fit to 0.01 and none exceeds the opacity, else 1.
#include <OpenImageIO/imagebuf.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace OIIO = OIIO_NAMESPACE;

static std::vector<float> rgb(const char* path, int& w, int& h) {
  OIIO::ImageBuf img(path);
  if (!img.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    std::fprintf(stderr, "imgsmoke: cannot read %s: %s\n", path, img.geterror().c_str());
    std::exit(2);
  }
  const OIIO::ROI roi = img.roi();
  w = roi.width();
  h = roi.height();
  std::vector<float> px(std::size_t(w) * h * 3);
  img.get_pixels(OIIO::ROI(roi.xbegin, roi.xend, roi.ybegin, roi.yend, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, px.data());
  return px;
}

int main(int argc, char** argv) {
  if (argc != 8) {
    std::fprintf(stderr, "usage: imgsmoke RENDER BACKGROUND S_R S_G S_B A T_MAX\n");
    return 2;
  }
  int w, h, bw, bh;
  const std::vector<float> p = rgb(argv[1], w, h), b = rgb(argv[2], bw, bh);
  if (w != bw || h != bh) {
    std::fprintf(stderr, "imgsmoke: %dx%d and %dx%d differ in size\n", w, h, bw, bh);
    return 2;
  }
  const double s[3] = {std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5])};
  const double opacity = 1.0 - std::exp(-std::atof(argv[6]) * std::atof(argv[7]));
  long strokes = 0, fit = 0, over = 0, n[2] = {0, 0};
  double mean[2][3] = {{0, 0, 0}, {0, 0, 0}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* pp = &p[(std::size_t(y) * w + x) * 3];
      const float* bb = &b[(std::size_t(y) * w + x) * 3];
      double num = 0, den = 0, diff = 0;
      for (int c = 0; c < 3; ++c) {
        num += (pp[c] - bb[c]) * (s[c] - bb[c]);
        den += (s[c] - bb[c]) * (s[c] - bb[c]);
        diff = std::max(diff, std::abs(double(pp[c]) - bb[c]));
      }
      if (diff < 0.004 || den == 0) continue;  // no stroke here
      ++strokes;
      const double f = num / den;
      double residual = 0;
      for (int c = 0; c < 3; ++c) residual = std::max(residual, std::abs(pp[c] - (bb[c] + f * (s[c] - bb[c]))));
      fit += residual < 0.01;
      over += f > opacity + 0.01;
      const int half = x < w / 2 ? 0 : 1;
      ++n[half];
      for (int c = 0; c < 3; ++c) mean[half][c] += pp[c];
    }
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 3; ++c) mean[k][c] /= std::max(1L, n[k]);
  std::printf("%ld stroke pixels, %ld fit B + f (S - B) to 0.01, %ld above the opacity %.4f\n", strokes, fit, over, opacity);
  std::printf("left half: %ld, mean rgb %.3f %.3f %.3f; right half: %ld, mean rgb %.3f %.3f %.3f\n", n[0], mean[0][0],
              mean[0][1], mean[0][2], n[1], mean[1][0], mean[1][1], mean[1][2]);
  const bool ok = strokes > 0 && fit >= 0.99 * strokes && over == 0;
  std::printf("%s\n", ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
