// The world's portable random generator: xoshiro256** seeded by splitmix64, with our own
// conversions to doubles and integers (never std::*_distribution, whose output differs between
// standard libraries). Its state is a line of text, so a checkpoint resumes it exactly.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace sdnav::envs {

class Rng {
 public:
  explicit Rng(uint64_t seed = 0) { seed_with(seed); }
  void seed_with(uint64_t seed);

  uint64_t next_u64();
  double uniform();                         // [0, 1), 53 random bits
  double uniform(double low, double high);  // [low, high)
  uint64_t below(uint64_t n);               // uniform in [0, n), unbiased; n > 0

  std::string state() const;                // "xoshiro256ss <4 hex words>"
  void set_state(const std::string& text);  // throws naming the text if malformed

 private:
  std::array<uint64_t, 4> s_{};
};

}  // namespace sdnav::envs
