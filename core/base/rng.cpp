#include "core/base/rng.h"

#include <bit>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "core/base/random_streams.h"

namespace sdnav::base {

namespace {

uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

constexpr const char* kStateTag = "xoshiro256ss";

// [0, n) from raw 64-bit draws without modulo bias: the lowest (2^64 mod n) values are rejected,
// so that every residue is equally likely. A rejection happens with probability < n / 2^64.
template <class Draw>
uint64_t unbiased_below(uint64_t n, Draw&& draw, const char* who) {
  if (n == 0) throw std::invalid_argument(std::string(who) + ": n must be > 0, got 0");
  const uint64_t threshold = (0 - n) % n;
  for (;;) {
    const uint64_t r = draw();
    if (r >= threshold) return r % n;
  }
}

}  // namespace

uint64_t splitmix64_next(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Rng::Rng(uint64_t seed) {
  uint64_t x = seed;
  for (auto& word : s_) word = splitmix64_next(x);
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

// The top 53 bits scaled by 2^-53: exact in a double, identical on every platform.
double Rng::uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

double Rng::normal() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  const double u1 = 1.0 - uniform();  // (0, 1]: log(u1) is finite
  const double u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_normal_ = radius * std::sin(angle);
  has_spare_normal_ = true;
  return radius * std::cos(angle);
}

uint64_t item_seed(uint64_t seed, RandomStream stream, uint64_t index) {
  SplitMix64 mix(seed ^ (stream.key * 0x9E3779B97F4A7C15ULL) ^ (index * 0xBF58476D1CE4E5B9ULL));
  mix.next();
  return mix.next();
}

uint64_t Rng::uniform_int(uint64_t n) {
  return unbiased_below(n, [this] { return next_u64(); }, "Rng::uniform_int");
}

uint64_t SplitMix64::uniform_int(uint64_t n) {
  return unbiased_below(n, [this] { return next(); }, "SplitMix64::uniform_int");
}

std::string Rng::state() const {
  std::ostringstream out;
  out << kStateTag << std::hex;
  for (uint64_t word : s_) out << ' ' << word;
  out << ' ' << (has_spare_normal_ ? 1 : 0) << ' ' << std::bit_cast<uint64_t>(spare_normal_);
  return out.str();
}

void Rng::set_state(const std::string& text) {
  std::istringstream in(text);
  std::string tag;
  std::array<uint64_t, 4> words{};
  int has_spare = -1;
  uint64_t spare_bits = 0;
  in >> tag >> std::hex;
  for (auto& word : words) in >> word;
  in >> has_spare >> spare_bits;
  const bool parsed = !in.fail();
  std::string rest;
  const bool trailing = static_cast<bool>(in >> rest);
  if (!parsed || tag != kStateTag || trailing || (has_spare != 0 && has_spare != 1) ||
      (words[0] | words[1] | words[2] | words[3]) == 0)
    throw std::runtime_error("Rng::set_state: expected \"" + std::string(kStateTag) +
                             " <4 hex words, not all 0> <0|1> <hex bits>\", got \"" + text + "\"");
  s_ = words;
  has_spare_normal_ = has_spare == 1;
  spare_normal_ = std::bit_cast<double>(spare_bits);
}

}  // namespace sdnav::base
