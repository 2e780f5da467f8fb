#include "volume/slice_image_io.h"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <stdexcept>

namespace hfvox::volume {
namespace {

std::string executable_folder() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  std::string path(buf, std::size_t(n));
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

const SliceImageIo* load() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("HFVOX_IMAGES_MODULE")) candidates.emplace_back(env);
  const std::string here = executable_folder();
  if (!here.empty()) candidates.push_back(here + "/hfvox_images.so");
#ifdef HFVOX_IMAGES_MODULE_PATH
  candidates.emplace_back(HFVOX_IMAGES_MODULE_PATH);
#endif
  std::string errors;
  for (const std::string& c : candidates) {
    if (void* h = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      using Entry = const SliceImageIo* (*)();
      if (auto entry = reinterpret_cast<Entry>(::dlsym(h, "hfvox_slice_image_io"))) return entry();
      errors += "\n  " + c + ": no entry point hfvox_slice_image_io";
    } else {
      errors += std::string("\n  ") + ::dlerror();
    }
  }
  throw std::runtime_error("cannot load the image module (OpenImageIO) hfvox_images.so:" + errors);
}

}  // namespace

const SliceImageIo& slice_image_io() {
  static const SliceImageIo* io = load();
  return *io;
}

}  // namespace hfvox::volume
