// The build's instruction-set level (core/isa.h) and the pinned GEMM blocking (core/runtime.h).
#include "core/isa.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/ops.h"
#include "core/runtime.h"

namespace sdnav::core {
namespace {

TEST(IsaLevel, IsOneOfTheFixedList) {
  const std::set<std::string> levels{"portable", "x86-64-v2", "x86-64-v3", "x86-64-v4"};
  EXPECT_TRUE(levels.count(isa_level())) << isa_level();
}

// Whatever this machine's caches are, a GEMM of core runs with the project's blocking.
TEST(GemmBlocking, IsPinnedOnceAnOpHasRunAGemm) {
  const Tensor x(Matrix::Ones(4, 3)), w(Matrix::Ones(2, 3)), b(Matrix::Zero(1, 2));
  EXPECT_EQ(linear(x, w, b).value()(0, 0), 3.0f);
  EXPECT_EQ(Eigen::l1CacheSize(), kGemmCacheSizes.l1);
  EXPECT_EQ(Eigen::l2CacheSize(), kGemmCacheSizes.l2);
  EXPECT_EQ(Eigen::l3CacheSize(), kGemmCacheSizes.l3);
}

}  // namespace
}  // namespace sdnav::core
