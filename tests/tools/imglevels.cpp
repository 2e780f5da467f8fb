// imglevels: the distinct colours of an image and how many pixels have each (8-bit values),
// most frequent first: "count r g b". The cartoon tests read level areas from it.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <tuple>
#include <vector>

namespace OIIO = OIIO_NAMESPACE;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: imglevels IMAGE\n");
    return 2;
  }
  OIIO::ImageBuf img(argv[1]);
  if (!img.read(0, 0, true, OIIO::TypeDesc::UINT8)) {
    std::fprintf(stderr, "imglevels: cannot read %s: %s\n", argv[1], img.geterror().c_str());
    return 2;
  }
  const OIIO::ROI roi = img.roi();
  std::map<std::tuple<int, int, int>, long> counts;
  std::vector<unsigned char> px(std::size_t(roi.width()) * roi.height() * roi.nchannels());
  img.get_pixels(roi, OIIO::TypeDesc::UINT8, px.data());
  const int nc = roi.nchannels();
  for (std::size_t i = 0; i < std::size_t(roi.width()) * roi.height(); ++i) {
    const unsigned char* p = &px[i * nc];
    counts[{p[0], nc > 1 ? p[1] : p[0], nc > 2 ? p[2] : p[0]}]++;
  }
  std::vector<std::pair<long, std::tuple<int, int, int>>> sorted;
  for (const auto& [c, n] : counts) sorted.push_back({n, c});
  std::sort(sorted.rbegin(), sorted.rend());
  for (const auto& [n, c] : sorted)
    std::printf("%ld %d %d %d\n", n, std::get<0>(c), std::get<1>(c), std::get<2>(c));
  return 0;
}
