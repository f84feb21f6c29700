#include "core/runtime.h"

#include <malloc.h>

#include "core/eigen.h"

namespace sdnav::core {
namespace {

// Freed memory up to this size stays with the process instead of going back to the kernel.
constexpr int kMallocTrimThreshold = 512 * 1024 * 1024;
// Blocks below this come from the heap, not from mmap: an H = 256 activation is 128 KiB, glibc's
// default threshold. (Setting either value also stops glibc from adapting them as it runs.)
constexpr int kMallocMmapThreshold = 32 * 1024 * 1024;

}  // namespace

void prepare_runtime() {
  static const bool prepared = [] {
    Eigen::setCpuCacheSizes(kGemmCacheSizes.l1, kGemmCacheSizes.l2, kGemmCacheSizes.l3);
    mallopt(M_TRIM_THRESHOLD, kMallocTrimThreshold);
    mallopt(M_MMAP_THRESHOLD, kMallocMmapThreshold);
    return true;
  }();
  (void)prepared;
}

}  // namespace sdnav::core
