// crossing_depth: the depth error of the first threshold crossings on the centre ray of the
// accuracy benchmark's cone volume (bench/accuracy/cone.hf: d = 1 - 2r in the unit cube), found
// by npr's VolumeCrossingFinder exactly as the patched POV-Ray finds them for that pixel.
//
//   crossing_depth VOLUME.df3 INTERPOLATE CROSSING T1,T2,...
//
// INTERPOLATE is POV-Ray's 0, 1 or 2; CROSSING is 0 (crossing exact) or N (crossing sampled N).
// The ray runs through the cube's centre along +z over the container's segment z = -0.3..1
// (cone_accuracy.pov's box), where level k (d >= Tk) is first reached at z = Tk / 2 in closed
// form. Prints the largest
// |measured - closed form| over the levels in voxel units (1/Nz of the cube), or "inf" when a
// level is not reached.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "npr/df3.h"
#include "npr/threshold_crossings.h"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: crossing_depth VOLUME.df3 INTERPOLATE CROSSING T1,T2,...\n");
    return 2;
  }
  std::vector<double> thresholds;
  std::stringstream in(argv[4]);
  std::string item;
  while (std::getline(in, item, ',')) thresholds.push_back(std::atof(item.c_str()));
  const std::string problem = npr::validateThresholds(thresholds.data(), int(thresholds.size()));
  if (!problem.empty()) {
    std::fprintf(stderr, "crossing_depth: thresholds '%s': %s\n", argv[4], problem.c_str());
    return 2;
  }
  const int crossing = std::atoi(argv[3]);
  if (crossing < 0) {
    std::fprintf(stderr, "crossing_depth: CROSSING must be 0 (exact) or N > 0 (sampled N), got '%s'\n", argv[3]);
    return 2;
  }
  try {
    auto volume = std::make_shared<const npr::Volume>(npr::readDf3File(argv[1]));
    npr::VolumeCrossingFinder finder(volume, npr::interpolationFromPovray(std::atoi(argv[2])));
    npr::CrossingOptions options;
    options.method = crossing > 0 ? npr::CrossingMethod::Sampled : npr::CrossingMethod::Exact;
    if (crossing > 0) options.samples = crossing;
    const npr::Ray ray{{0.5, 0.5, 0.0}, {0.0, 0.0, 1.0}};
    const npr::CrossingResult r = finder.find(ray, -0.3, 1.0, thresholds.data(), int(thresholds.size()), options);
    double worst = 0;
    for (std::size_t k = 0; k < thresholds.size(); ++k) {
      if (int(k) >= r.level) {
        std::printf("inf\n");
        return 0;
      }
      worst = std::fmax(worst, std::abs(r.firstCrossing[k] - thresholds[k] / 2) * volume->nz());
    }
    std::printf("%.6f\n", worst);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crossing_depth: %s\n", e.what());
    return 1;
  }
  return 0;
}
