#include "volume/slice_image_io.h"

#include "volume/module_loader.h"

#ifndef HFVOX_IMAGES_MODULE_PATH
#define HFVOX_IMAGES_MODULE_PATH ""
#endif

namespace hfvox::volume {

const SliceImageIo& slice_image_io() {
  static const SliceImageIo* io = static_cast<const SliceImageIo*>(load_module(
      "hfvox_images.so", "HFVOX_IMAGES_MODULE", HFVOX_IMAGES_MODULE_PATH, "hfvox_slice_image_io", "image (OpenImageIO)"));
  return *io;
}

}  // namespace hfvox::volume
