#include "nets/agent/noise.h"

#include <stdexcept>
#include <string>

namespace sdnav::nets {

OuNoise::OuNoise(int size, OuNoiseOptions options) : options_(options), x_(size, options.mu) {}

void OuNoise::reset() { x_.assign(x_.size(), options_.mu); }

const std::vector<double>& OuNoise::sample(base::Rng& rng) {
  for (double& x : x_) x += options_.theta * (options_.mu - x) + options_.sigma * rng.normal();
  return x_;
}

void OuNoise::set_value(std::vector<double> x) {
  if (x.size() != x_.size())
    throw std::runtime_error("OU noise state has " + std::to_string(x.size()) + " components, expected " +
                             std::to_string(x_.size()));
  x_ = std::move(x);
}

std::vector<double> gaussian_noise(int size, double sigma, base::Rng& rng) {
  std::vector<double> n(size);
  for (double& v : n) v = sigma * rng.normal();
  return n;
}

}  // namespace sdnav::nets
