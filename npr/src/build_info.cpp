#include "npr/build_info.h"

namespace npr {

const char* build_banner() {
  return "patched by hfnpr for artistic rendering of functional volumes "
         "(extended DF3, npr_threshold, npr_strokes)";
}

}  // namespace npr
