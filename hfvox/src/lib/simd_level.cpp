#include "lib/simd_level.h"

namespace hfvox::lib::detail {

bool simd_level_supported(SimdLevel level) {
  __builtin_cpu_init();
  switch (level) {
    case SimdLevel::Scalar: return true;
    case SimdLevel::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case SimdLevel::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512vl") && simd_level_supported(SimdLevel::Avx2);
  }
  return false;
}

SimdLevel best_simd_level() {
  static const SimdLevel best = [] {
    if (simd_level_supported(SimdLevel::Avx512)) return SimdLevel::Avx512;
    if (simd_level_supported(SimdLevel::Avx2)) return SimdLevel::Avx2;
    return SimdLevel::Scalar;
  }();
  return best;
}

const char* simd_level_name(SimdLevel level) {
  switch (level) {
    case SimdLevel::Scalar: return "scalar";
    case SimdLevel::Avx2: return "avx2";
    case SimdLevel::Avx512: return "avx512";
  }
  return "?";
}

}  // namespace hfvox::lib::detail
