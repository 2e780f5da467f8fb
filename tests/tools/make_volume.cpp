// make_volume: small analytic volumes for the renderer tests, written with npr's DF3 writer.
//
//   make_volume KIND OUT.df3 N [stock8|stock16|stock32|float|text] [cyclic]
//
// KIND: cone    d = max(0, 1 - 2 r), r = distance from the cube's centre (levels are spheres)
//       ramp    d = x
//       const   d = 0.5
// Samples sit where the renderer looks them up: vertex-centred (i/N) for stock files,
// voxel-centred ((i + 0.5)/N) for extended ones.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "npr/df3.h"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: make_volume cone|ramp|const OUT.df3 N [stock8|stock16|stock32|float|text] [cyclic]\n");
    return 2;
  }
  const std::string kind = argv[1], out = argv[2];
  const int n = std::atoi(argv[3]);
  const std::string fmt = argc > 4 ? argv[4] : "float";
  npr::Df3Format format;
  if (fmt == "stock8" || fmt == "stock16" || fmt == "stock32") {
    format.kind = npr::Df3Kind::Stock;
    format.type = fmt == "stock8" ? npr::SampleType::UInt8 : fmt == "stock16" ? npr::SampleType::UInt16 : npr::SampleType::UInt32;
  } else if (fmt == "float" || fmt == "text") {
    format.kind = npr::Df3Kind::Extended;
    format.type = npr::SampleType::Float32;
    format.encoding = fmt == "text" ? npr::Df3Encoding::Text : npr::Df3Encoding::Binary;
    format.cyclic = argc > 5 && std::strcmp(argv[5], "cyclic") == 0;
  } else {
    std::fprintf(stderr, "make_volume: unknown format %s\n", fmt.c_str());
    return 2;
  }
  if (n < 1) {
    std::fprintf(stderr, "make_volume: N must be >= 1\n");
    return 2;
  }
  try {
    npr::Volume v(n, n, n, format);
    const double offset = format.kind == npr::Df3Kind::Stock ? 0.0 : 0.5;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double x = (i + offset) / n, y = (j + offset) / n, z = (k + offset) / n;
          double d = 0;
          if (kind == "cone") {
            const double r = std::sqrt((x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5) + (z - 0.5) * (z - 0.5));
            d = std::fmax(0.0, 1.0 - 2.0 * r);
          } else if (kind == "ramp") {
            d = x;
          } else if (kind == "const") {
            d = 0.5;
          } else {
            std::fprintf(stderr, "make_volume: unknown kind %s\n", kind.c_str());
            return 2;
          }
          v.setDensity(i, j, k, d);
        }
    npr::writeDf3File(out, v);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_volume: %s\n", e.what());
    return 1;
  }
  return 0;
}
