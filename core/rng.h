// Rng: a portable, checkpointable random generator (xoshiro256** seeded by splitmix64).
// Every conversion to floating point is our own arithmetic, so the same seed gives the same
// numbers with any compiler and standard library (std::*_distribution does not).
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace sdnav::core {

class Rng {
 public:
  explicit Rng(uint64_t seed = 0);

  uint64_t next_u64();
  double uniform();                     // [0, 1) with 53 random bits
  double uniform(double lo, double hi); // [lo, hi)
  double normal();                      // standard normal, Box-Muller; the spare value is part of the state
  uint64_t uniform_int(uint64_t n);     // [0, n) without modulo bias; throws if n == 0

  // Text form of the whole state ("xoshiro256ss <s0> <s1> <s2> <s3> <has_spare> <spare bits>", hex);
  // set_state(state()) continues the exact same stream. set_state throws on malformed text.
  std::string state() const;
  void set_state(const std::string& text);

 private:
  std::array<uint64_t, 4> s_{};
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

}  // namespace sdnav::core
