// Brush images read from files through the OpenImageIO module: alpha or luminance is the
// coverage, in PNG, TIFF and EXR; a missing file and a file that is no image are named.
// (A separate executable: it links OpenImageIO itself to write the test images.)
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "npr/brush_image_file.h"

namespace npr {
namespace {

class BrushFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/hfnpr-brush-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }

  // A 4 x 2 image: channel c of pixel i is value(i, c).
  std::string write(const std::string& name, int channels, OIIO::TypeDesc type, bool alpha) {
    const std::string path = dir_ + "/" + name;
    OIIO::ImageSpec spec(4, 2, channels, type);
    if (alpha) spec.alpha_channel = channels - 1;
    std::vector<float> px;
    for (int i = 0; i < 8; ++i)
      for (int c = 0; c < channels; ++c) px.push_back(value(i, c));
    auto out = OIIO::ImageOutput::create(path);
    EXPECT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, px.data()) && out->close());
    return path;
  }
  static float value(int i, int c) { return float((i * 3 + c * 5) % 8) / 7.0f; }
  std::string dir_;
};

TEST_F(BrushFiles, APngWithAlphaGivesItsAlphaAsCoverage) {
  const BrushImage b = readBrushImage(write("dab.png", 4, OIIO::TypeDesc::UINT16, true));
  ASSERT_EQ(b.width(), 4);
  ASSERT_EQ(b.height(), 2);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(b.at(i % 4, i / 4), value(i, 3), 1e-4) << "pixel " << i;
}

TEST_F(BrushFiles, AGreyPngWithoutAlphaGivesItsGreyAsCoverage) {
  const BrushImage b = readBrushImage(write("grey.png", 1, OIIO::TypeDesc::UINT16, false));
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(b.at(i % 4, i / 4), value(i, 0), 1e-4);
}

TEST_F(BrushFiles, AnRgbTiffWithoutAlphaGivesItsLuminance) {
  const BrushImage b = readBrushImage(write("rgb.tif", 3, OIIO::TypeDesc::UINT16, false));
  for (int i = 0; i < 8; ++i) {
    const double y = 0.2126 * value(i, 0) + 0.7152 * value(i, 1) + 0.0722 * value(i, 2);
    EXPECT_NEAR(b.at(i % 4, i / 4), y, 1e-4);
  }
}

TEST_F(BrushFiles, AnExrWithAlphaIsReadToo) {
  const BrushImage b = readBrushImage(write("dab.exr", 4, OIIO::TypeDesc::HALF, true));
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(b.at(i % 4, i / 4), value(i, 3), 1e-3);
}

std::string messageOf(const std::string& path) {
  try {
    readBrushImage(path);
  } catch (const BrushImageError& e) {
    return e.what();
  }
  return "";
}

TEST_F(BrushFiles, AMissingFileIsNamed) {
  const std::string m = messageOf(dir_ + "/no_such_dab.png");
  EXPECT_NE(m.find("no_such_dab.png\": cannot open the file"), std::string::npos) << m;
}

TEST_F(BrushFiles, AFileThatIsNotAnImageIsNamed) {
  const std::string path = dir_ + "/notes.png";
  std::ofstream(path) << "these are not pixels\n";
  const std::string m = messageOf(path);
  EXPECT_NE(m.find("notes.png\" is not an image OpenImageIO can read"), std::string::npos) << m;
}

}  // namespace
}  // namespace npr
