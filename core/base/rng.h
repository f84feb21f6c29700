// The project's random generators: portable and checkpointable, the same numbers from the same
// seed with any compiler and standard library, because every conversion to floating point or to
// an index is our own arithmetic (std::*_distribution differs between standard libraries).
//
//   Rng         xoshiro256** seeded by splitmix64: the world's scenes, the agents' initialisers and
//               noise, replay sampling. Its state is one line of text, so a checkpoint resumes it.
//   SplitMix64  the splitmix64 sequence itself (Steele et al. 2014): derived seeds and the bootstrap
//               of tools/results/stats.h, whose published numbers are its draws.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace sdnav::base {

// One splitmix64 step: advances `state` and returns the next output.
uint64_t splitmix64_next(uint64_t& state);

class Rng {
 public:
  explicit Rng(uint64_t seed = 0);

  uint64_t next_u64();
  double uniform();                     // [0, 1) with 53 random bits
  double uniform(double lo, double hi); // [lo, hi)
  double normal();                      // standard normal, Box-Muller; the spare value is part of the state
  uint64_t uniform_int(uint64_t n);     // [0, n) without modulo bias; throws std::invalid_argument if n == 0

  // Text form of the whole state ("xoshiro256ss <s0> <s1> <s2> <s3> <has_spare> <spare bits>", hex);
  // set_state(state()) continues the exact same stream. set_state throws std::runtime_error
  // naming the text when it is anything else, the four-word form without the spare normal that
  // early checkpoints held included.
  std::string state() const;
  void set_state(const std::string& text);

 private:
  std::array<uint64_t, 4> s_{};
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next() { return splitmix64_next(state_); }
  uint64_t uniform_int(uint64_t n);  // as Rng::uniform_int

 private:
  uint64_t state_;
};

}  // namespace sdnav::base
