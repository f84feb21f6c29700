// Rng: the published xoshiro256** / splitmix64 streams, ranges, and exact state round trips.
#include "core/base/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace sdnav::base {
namespace {

TEST(Rng, SeedingIsSplitmix64) {
  // splitmix64 from 0: the reference implementation's first four outputs.
  EXPECT_EQ(Rng(0).state(), "xoshiro256ss e220a8397b1dcdaf 6e789e6aa1b965f4 6c45d188009454f f88bb8a8724c81ec 0 0");
}

TEST(Rng, StreamIsXoshiro256StarStar) {
  // Reference xoshiro256** outputs from the state {1, 2, 3, 4}.
  Rng rng;
  rng.set_state("xoshiro256ss 1 2 3 4 0 0");
  EXPECT_EQ(rng.next_u64(), 11520u);
  EXPECT_EQ(rng.next_u64(), 0u);
  EXPECT_EQ(rng.next_u64(), 1509978240u);
  EXPECT_EQ(rng.next_u64(), 1215971899390074240u);
}

TEST(Rng, UniformIsTopBitsOverTwoToThe53) {
  Rng a(5), b(5);
  for (int i = 0; i < 100; ++i) {
    const double u = a.uniform();
    EXPECT_EQ(u, static_cast<double>(b.next_u64() >> 11) / 9007199254740992.0);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  Rng c(6);
  for (int i = 0; i < 100; ++i) {
    const double v = c.uniform(-2.0, 3.0);
    EXPECT_GE(v, -2.0);
    EXPECT_LT(v, 3.0);
  }
}

TEST(Rng, NormalHasUnitMomentsAndUsesTheSpare) {
  Rng rng(7);
  double sum = 0.0, sum_sq = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    sum += z;
    sum_sq += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sum_sq / n, 1.0, 0.04);
  // Two normals consume exactly two uniforms (one Box-Muller pair).
  Rng a(8), b(8);
  a.normal();
  a.normal();
  b.uniform();
  b.uniform();
  EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, UniformIntIsInRangeAndCoversIt) {
  Rng rng(9);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 7000; ++i) {
    const uint64_t k = rng.uniform_int(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, 1000, 150);
  EXPECT_EQ(rng.uniform_int(1), 0u);
  EXPECT_THROW(rng.uniform_int(0), std::invalid_argument);
}

TEST(Rng, StateRoundTripContinuesTheExactStreamIncludingTheSpareNormal) {
  Rng rng(10);
  rng.normal();  // leaves a spare normal in the state
  const std::string saved = rng.state();
  std::vector<double> expected;
  for (int i = 0; i < 5; ++i) expected.push_back(rng.normal());
  expected.push_back(rng.uniform());
  Rng restored(999);
  restored.set_state(saved);
  EXPECT_EQ(restored.state(), saved);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(restored.normal(), expected[i]);
  EXPECT_EQ(restored.uniform(), expected[5]);
}

TEST(Rng, UniformIntMatchesTheWorldsFormerRuleAwayFromTheRejectedBands) {
  // The world's generator rejected the top (2^64 - 1) mod n + 1 raw draws, this one rejects the
  // lowest 2^64 mod n: for the n the project draws with, neither band is ever hit, and every
  // other draw maps to the same index r % n. So the world's scenes are the same draws as before.
  Rng a(13), raw(13);
  for (uint64_t n : {2ull, 3ull, 7ull, 100ull, 1000003ull}) {
    for (int i = 0; i < 1000; ++i) EXPECT_EQ(a.uniform_int(n), raw.next_u64() % n);
  }
}

TEST(Rng, SetStateRejectsMalformedText) {
  Rng rng(11);
  const std::string good = rng.state();
  for (const std::string& bad : {std::string(""), std::string("xoshiro256ss 1 2 3"),
                                std::string("xoshiro256ss 1 2 3 4"), std::string("mt19937 1 2 3 4 0 0"),
                                std::string("xoshiro256ss 1 2 3 4 2 0"), std::string("xoshiro256ss 0 0 0 0 0 0"),
                                std::string("xoshiro256ss 1 2 3 4 0 0 extra"), std::string("xoshiro256ss 1 2 zz 4 0 0")}) {
    EXPECT_THROW(rng.set_state(bad), std::runtime_error) << bad;
    EXPECT_EQ(rng.state(), good) << "a rejected state must leave the generator unchanged";
  }
}

TEST(SplitMix64, ReferenceSequence) {
  // First outputs for seed 1234567 from Vigna's reference splitmix64.c.
  SplitMix64 rng(1234567);
  EXPECT_EQ(rng.next(), 6457827717110365317ull);
  EXPECT_EQ(rng.next(), 3203168211198807973ull);
  EXPECT_EQ(rng.next(), 9817491932198370423ull);
}

TEST(SplitMix64, UniformIntIsRoughlyUniform) {
  SplitMix64 rng(7);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 30000; ++i) ++counts[rng.uniform_int(3)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
  EXPECT_THROW(rng.uniform_int(0), std::invalid_argument);
}

}  // namespace
}  // namespace sdnav::base
