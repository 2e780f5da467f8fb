// volume_check: judges the images that the volume CLI tests render with stock POV-Ray.
//
//   volume_check slab IMAGE MODEL.hf --bbox x0,y0,z0,x1,y1,z1 --res N --slice K
//       IMAGE shows slice K of a stock N^3 DF3 of the model's s[1] (0 where f < 0), rendered
//       with `interpolate 0` over the unit square, +x right and +y up. Stock's interpolate 0
//       shows sample i over [i/N, (i+1)/N); the sample was taken at x0 + i/N (x1 - x0).
//       Every pixel must equal round(255 s) of the model's own value there, within 1.
//   volume_check centroid IMAGE --expect PX,PY --tol T
//       The centroid of the pixels brighter than half the brightest must be within T pixels
//       of (PX, PY) (pixel units, origin at the top-left corner of the image).
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hfvox/hfvox.h"

namespace {

struct Image {
  int w = 0, h = 0;
  std::vector<float> grey;  // first channel, 0..1
};

Image load(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    std::fprintf(stderr, "volume_check: %s: cannot read: %s\n", path.c_str(), OIIO::geterror().c_str());
    std::exit(2);
  }
  const OIIO::ImageSpec& s = in->spec();
  Image img;
  img.w = s.width;
  img.h = s.height;
  std::vector<float> all(size_t(s.width) * s.height * s.nchannels);
  in->read_image(0, 0, 0, s.nchannels, OIIO::TypeDesc::FLOAT, all.data());
  img.grey.resize(size_t(s.width) * s.height);
  for (size_t p = 0; p < img.grey.size(); ++p) img.grey[p] = all[p * s.nchannels];
  return img;
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::strtod(item.c_str(), nullptr));
  return v;
}

std::string option(int argc, char** argv, const std::string& name) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == name) return argv[i + 1];
  std::fprintf(stderr, "volume_check: missing %s\n", name.c_str());
  std::exit(2);
}

int slab(int argc, char** argv) {
  const Image img = load(argv[2]);
  std::ifstream in(argv[3]);
  std::stringstream src;
  src << in.rdbuf();
  const std::vector<double> b = numbers(option(argc, argv, "--bbox"));
  const int n = std::atoi(option(argc, argv, "--res").c_str());
  const int k = std::atoi(option(argc, argv, "--slice").c_str());
  hfvox::CompileOptions o;
  o.outputs.f = true;
  o.outputs.s = {1};
  const hfvox::Model m = hfvox::Model::compile(src.str(), argv[3], o);
  auto ev = m.make_evaluator();
  int bad = 0, nonzero = 0;
  for (int py = 0; py < img.h; ++py)
    for (int px = 0; px < img.w; ++px) {
      const double u = (px + 0.5) / img.w, v = 1.0 - (py + 0.5) / img.h;
      const int i = int(std::floor(u * n)), j = int(std::floor(v * n));
      double p[3] = {b[0] + double(i) / n * (b[3] - b[0]), b[1] + double(j) / n * (b[4] - b[1]),
                     b[2] + double(k) / n * (b[5] - b[2])};
      double out[2];
      ev->evaluate(p, 1, out, nullptr);
      const double s = out[0] >= 0 ? std::fmin(1.0, std::fmax(0.0, out[1])) : 0.0;
      const long want = std::lround(s * 255.0);
      const long got = std::lround(img.grey[size_t(py) * img.w + px] * 255.0);
      nonzero += want > 0;
      if (std::labs(want - got) > 1) {
        if (bad < 10)
          std::fprintf(stderr, "pixel (%d, %d): sample (%d, %d, %d) at (%g, %g, %g): model %ld/255, image %ld/255\n",
                       px, py, i, j, k, p[0], p[1], p[2], want, got);
        ++bad;
      }
    }
  std::printf("%d of %d pixels differ from the model by more than 1/255; %d pixels with density\n", bad,
              img.w * img.h, nonzero);
  if (nonzero == 0) {
    std::fprintf(stderr, "volume_check: the slice holds no density: the test would prove nothing\n");
    return 1;
  }
  return bad ? 1 : 0;
}

int centroid(int argc, char** argv) {
  const Image img = load(argv[2]);
  const std::vector<double> want = numbers(option(argc, argv, "--expect"));
  const double tol = std::strtod(option(argc, argv, "--tol").c_str(), nullptr);
  float peak = 0;
  for (float g : img.grey) peak = std::fmax(peak, g);
  double sx = 0, sy = 0, count = 0;
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x)
      if (img.grey[size_t(y) * img.w + x] > 0.5f * peak) {
        sx += x + 0.5;
        sy += y + 0.5;
        count += 1;
      }
  if (peak <= 0 || count == 0) {
    std::fprintf(stderr, "volume_check: %s is black\n", argv[2]);
    return 1;
  }
  const double cx = sx / count, cy = sy / count, d = std::hypot(cx - want[0], cy - want[1]);
  std::printf("bright pixels: %g, centroid (%.3f, %.3f), expected (%.3f, %.3f), distance %.3f px (tolerance %g)\n",
              count, cx, cy, want[0], want[1], d, tol);
  return d <= tol ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[1]) == "slab") return slab(argc, argv);
  if (argc >= 3 && std::string(argv[1]) == "centroid") return centroid(argc, argv);
  std::fprintf(stderr, "usage: volume_check slab IMAGE MODEL ... | centroid IMAGE ...\n");
  return 2;
}
