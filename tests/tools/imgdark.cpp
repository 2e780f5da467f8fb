// imgdark: the pixels of an image darker than a threshold (mean of r, g, b in 0..1, as
// stored), one "x y" line each, for tests that check where strokes were drawn.
#include <OpenImageIO/imagebuf.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace OIIO = OIIO_NAMESPACE;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: imgdark IMAGE THRESHOLD\n");
    return 2;
  }
  const float limit = std::strtof(argv[2], nullptr);
  OIIO::ImageBuf img(argv[1]);
  if (!img.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    std::fprintf(stderr, "imgdark: cannot read %s: %s\n", argv[1], img.geterror().c_str());
    return 2;
  }
  const OIIO::ROI roi = img.roi();
  const int nc = roi.nchannels();
  std::vector<float> px(std::size_t(roi.width()) * roi.height() * nc);
  img.get_pixels(roi, OIIO::TypeDesc::FLOAT, px.data());
  for (int y = 0; y < roi.height(); ++y)
    for (int x = 0; x < roi.width(); ++x) {
      const float* p = &px[(std::size_t(y) * roi.width() + x) * nc];
      const float grey = nc >= 3 ? (p[0] + p[1] + p[2]) / 3.0f : p[0];
      if (grey < limit) std::printf("%d %d\n", x, y);
    }
  return 0;
}
