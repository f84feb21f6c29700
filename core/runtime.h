// Process-wide settings core's ops rely on, applied once, before core's first GEMM (every op that
// runs one calls prepare_runtime() first; a backward always follows its forward):
// - Eigen's cache sizes, pinned to kGemmCacheSizes. Eigen would read the caches of the machine it
//   runs on, and its GEMM blocking, which follows them, decides the order of the sums over the
//   inner dimension; pinned, every machine of one level computes the same bits (docs/regression.md).
// - glibc malloc's trim and mmap thresholds, fixed. By default every update frees its graph, glibc
//   hands the top of the heap back to the kernel, and the next update takes it again: brk calls,
//   page faults and the zeroing of fresh pages were a fifth of a training run's time
//   (docs/performance.md). Memory use is unchanged at its peak.
#pragma once

#include <cstddef>

namespace sdnav::core {

// What Eigen is told in place of the detected cache sizes. Only the order of the sums depends on
// them (and speed a little); the values are this project's, not the machine's.
struct GemmCacheSizes {
  std::ptrdiff_t l1, l2, l3;
};
inline constexpr GemmCacheSizes kGemmCacheSizes{32 * 1024, 1024 * 1024, 32 * 1024 * 1024};

// Applies the settings above the first time it is called in a process; later calls cost a check.
void prepare_runtime();

}  // namespace sdnav::core
