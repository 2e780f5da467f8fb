// The vector instruction sets the library's batch kernels are written for, picked at run time:
// the build targets plain x86-64 (SSE2), and the AVX2 and AVX-512 kernels live in files of their
// own compiled for those sets, called only after this check. Internal to hfvox/src/lib.
#pragma once

namespace hfvox::lib::detail {

enum class SimdLevel { Scalar, Avx2, Avx512 };

// Avx512: AVX-512 F, DQ and VL; Avx2: AVX2 and FMA.
bool simd_level_supported(SimdLevel level);

// The widest supported level (checked once).
SimdLevel best_simd_level();

const char* simd_level_name(SimdLevel level);

}  // namespace hfvox::lib::detail
