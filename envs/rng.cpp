// xoshiro256** (Blackman and Vigna, public domain reference algorithm), seeded by splitmix64.
#include "envs/rng.h"

#include <cinttypes>
#include <cstdio>
#include <stdexcept>

namespace sdnav::envs {
namespace {

uint64_t splitmix64(uint64_t& x) {
  uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

void Rng::seed_with(uint64_t seed) {
  uint64_t x = seed;
  for (auto& word : s_) word = splitmix64(x);
}

uint64_t Rng::next_u64() {
  const uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() {
  // The top 53 bits scaled by 2^-53: exact in a double, identical on every platform.
  return static_cast<double>(next_u64() >> 11) * 0x1.0p-53;
}

double Rng::uniform(double low, double high) { return low + (high - low) * uniform(); }

uint64_t Rng::below(uint64_t n) {
  if (n == 0) throw std::runtime_error("Rng::below: n must be positive, got 0");
  // Rejection of the incomplete last block keeps every value equally likely.
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t x;
  do {
    x = next_u64();
  } while (x >= limit);
  return x % n;
}

std::string Rng::state() const {
  char text[96];
  std::snprintf(text, sizeof text, "xoshiro256ss %016" PRIx64 " %016" PRIx64 " %016" PRIx64 " %016" PRIx64,
                s_[0], s_[1], s_[2], s_[3]);
  return text;
}

void Rng::set_state(const std::string& text) {
  std::array<uint64_t, 4> words{};
  char tail = 0;
  const int n = std::sscanf(text.c_str(), "xoshiro256ss %" SCNx64 " %" SCNx64 " %" SCNx64 " %" SCNx64 " %c",
                            &words[0], &words[1], &words[2], &words[3], &tail);
  if (n != 4) throw std::runtime_error("env RNG state must be 'xoshiro256ss' and 4 hex words, got '" + text + "'");
  if ((words[0] | words[1] | words[2] | words[3]) == 0)
    throw std::runtime_error("env RNG state must not be all zero, got '" + text + "'");
  s_ = words;
}

}  // namespace sdnav::envs
