// What fixes the arithmetic of this build: the instruction-set level it was compiled for (CMake's
// SDNAV_ISA) and the cache sizes Eigen's GEMM blocking follows. Eigen would read the caches of the
// machine it runs on, and its blocking decides the order of the sums over the inner dimension;
// pinned, every machine of one level computes the same bits (docs/regression.md).
#pragma once

#include <cstddef>

namespace sdnav::core {

// "portable" (plain x86-64), "x86-64-v2", "x86-64-v3" or "x86-64-v4".
const char* isa_level();

// What Eigen is told in place of the detected cache sizes. Only the order of the sums depends on
// them (and speed a little); the values are this project's, not the machine's.
struct GemmCacheSizes {
  std::ptrdiff_t l1, l2, l3;
};
inline constexpr GemmCacheSizes kGemmCacheSizes{32 * 1024, 1024 * 1024, 32 * 1024 * 1024};

// Gives Eigen kGemmCacheSizes, once per process; every core op that runs a GEMM calls it first.
void pin_gemm_blocking();

}  // namespace sdnav::core
