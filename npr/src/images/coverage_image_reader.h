#pragma once
// The entry point of the image module (npr_images.so, built from coverage_image_reader.cpp
// with OpenImageIO): what npr's brush_image_file.cpp finds with dlsym.

#include <string>
#include <vector>

namespace npr::detail {

struct CoverageImageReader {
  // The file's coverage (alpha, else luminance), row-major, top row first. Throws
  // std::runtime_error with a message naming the file and the problem.
  void (*read)(const std::string& path, int maxSide, int& width, int& height, std::vector<float>& coverage);
};

}  // namespace npr::detail

extern "C" const npr::detail::CoverageImageReader* npr_coverage_image_reader();
