// imgcmp: compare two images with OpenImageIO, the way our image tests judge them.
//
//   imgcmp A B [--max-diff D] [--max-fraction F] [--diff-out FILE]
//
// Passes (exit 0) when no channel of any pixel differs by more than D (default 0: identical),
// or when the pixels that do differ by more than D are at most a fraction F of all pixels
// (default 0). Prints the statistics either way; on failure writes |A - B| scaled to full
// range into FILE when given. Exit 1: images differ; exit 2: cannot read or sizes differ.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace OIIO = OIIO_NAMESPACE;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: imgcmp A B [--max-diff D] [--max-fraction F] [--diff-out FILE]\n");
    return 2;
  }
  std::string a_name = argv[1], b_name = argv[2], diff_out;
  float max_diff = 0.0f;
  double max_fraction = 0.0;
  for (int i = 3; i < argc; ++i) {
    std::string arg = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "imgcmp: %s needs a value\n", arg.c_str());
      return 2;
    }
    if (arg == "--max-diff") max_diff = std::strtof(argv[++i], nullptr);
    else if (arg == "--max-fraction") max_fraction = std::strtod(argv[++i], nullptr);
    else if (arg == "--diff-out") diff_out = argv[++i];
    else {
      std::fprintf(stderr, "imgcmp: unknown option %s\n", arg.c_str());
      return 2;
    }
  }
  OIIO::ImageBuf a(a_name), b(b_name);
  if (!a.read(0, 0, true, OIIO::TypeDesc::FLOAT) || !b.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    std::fprintf(stderr, "imgcmp: cannot read %s\n", (a.has_error() ? a : b).geterror().c_str());
    return 2;
  }
  const OIIO::ROI ra = a.roi(), rb = b.roi();
  if (ra.width() != rb.width() || ra.height() != rb.height() || ra.nchannels() != rb.nchannels()) {
    std::fprintf(stderr, "imgcmp: %s is %dx%dx%d but %s is %dx%dx%d\n", a_name.c_str(), ra.width(),
                 ra.height(), ra.nchannels(), b_name.c_str(), rb.width(), rb.height(), rb.nchannels());
    return 2;
  }
  // failthresh = max_diff: pixels above it count as failures.
  OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(a, b, max_diff, max_diff);
  const double pixels = double(ra.width()) * ra.height();
  const double fraction = double(r.nfail) / pixels;
  std::printf("imgcmp: %s vs %s: %.0f pixels, %llu differ by more than %g (%.4f%%), max diff %g "
              "(x=%d y=%d c=%d), mean diff %g\n",
              a_name.c_str(), b_name.c_str(), pixels, (unsigned long long)r.nfail, max_diff,
              100.0 * fraction, r.maxerror, r.maxx, r.maxy, r.maxc, r.meanerror);
  const bool pass = r.nfail == 0 || fraction <= max_fraction;
  if (!pass && !diff_out.empty()) {
    OIIO::ImageBuf d = OIIO::ImageBufAlgo::absdiff(a, b);
    if (r.maxerror > 0) d = OIIO::ImageBufAlgo::mul(d, float(1.0 / r.maxerror));
    if (d.write(diff_out)) std::printf("imgcmp: difference image written to %s\n", diff_out.c_str());
  }
  return pass ? 0 : 1;
}
