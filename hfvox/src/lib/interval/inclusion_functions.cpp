#include "lib/interval/inclusion_functions.h"

namespace hfvox::lib::detail {

IntervalFn interval_function(std::string_view) { return nullptr; }

}  // namespace hfvox::lib::detail
