#include "npr/brush_image_file.h"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <mutex>
#include <vector>

#include "images/coverage_image_reader.h"

namespace npr {
namespace {

std::string executableFolder() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  const std::string path(buf, std::size_t(n));
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

// $HFNPR_IMAGES_MODULE, else npr_images.so beside the running program, else the build tree's.
const detail::CoverageImageReader* loadReader(std::string& errors) {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("HFNPR_IMAGES_MODULE")) candidates.emplace_back(env);
  const std::string here = executableFolder();
  if (!here.empty()) candidates.push_back(here + "/npr_images.so");
#ifdef NPR_IMAGES_MODULE_PATH
  candidates.emplace_back(NPR_IMAGES_MODULE_PATH);
#endif
  for (const std::string& c : candidates) {
    if (void* h = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      using Entry = const detail::CoverageImageReader* (*)();
      if (auto entry = reinterpret_cast<Entry>(::dlsym(h, "npr_coverage_image_reader"))) return entry();
      errors += "; " + c + ": no entry point npr_coverage_image_reader";
    } else {
      errors += std::string("; ") + ::dlerror();
    }
  }
  return nullptr;
}

}  // namespace

BrushImage readBrushImage(const std::string& path) {
  static std::once_flag once;
  static const detail::CoverageImageReader* reader = nullptr;
  static std::string loadErrors;
  std::call_once(once, [] { reader = loadReader(loadErrors); });
  if (reader == nullptr)
    throw BrushImageError("\"" + path + "\": cannot load the image module npr_images.so (OpenImageIO)" + loadErrors);
  if (::access(path.c_str(), R_OK) != 0) throw BrushImageError("\"" + path + "\": cannot open the file");
  int width = 0, height = 0;
  std::vector<float> coverage;
  try {
    reader->read(path, kMaxBrushImageSide, width, height, coverage);
    return BrushImage(width, height, std::move(coverage));
  } catch (const std::exception& e) {
    throw BrushImageError(e.what());
  }
}

}  // namespace npr
