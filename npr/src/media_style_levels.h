// The checks of npr_threshold's `edges`, `gradual` and `auto` (internal to npr: finalize()).
#ifndef NPR_SRC_MEDIA_STYLE_LEVELS_H
#define NPR_SRC_MEDIA_STYLE_LEVELS_H

#include <string>

#include "npr/media_style.h"

namespace npr {

// "" when usable, else a message naming the keyword and the value.
std::string checkThresholdLevels(const ThresholdStyle& style);

}  // namespace npr

#endif
