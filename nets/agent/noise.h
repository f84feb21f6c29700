// Exploration noise (eq. 10): a_t = mu(s_t) + epsilon * N_t.
//
// OrnsteinUhlenbeck gives temporally correlated noise, as the paper uses for SDDPG-NAV and
// Lillicrap et al. for DDPG; Gaussian is TD3's. Both draw from a generator the caller owns, so the
// agent's single exploration stream is what a checkpoint saves.
#pragma once

#include <vector>

#include "core/base/rng.h"

namespace sdnav::nets {

struct OuNoiseOptions {
  double theta = 0.15;  // mean reversion per step (Lillicrap et al. 2016)
  double sigma = 0.2;   // diffusion per step
  double mu = 0.0;      // long-run mean
};

class OuNoise {
 public:
  OuNoise(int size, OuNoiseOptions options);
  void reset();  // back to mu: a new episode's process (Algorithm 1, line 8)
  // x <- x + theta (mu - x) + sigma * N(0, 1), per component; returns x.
  const std::vector<double>& sample(base::Rng& rng);
  const std::vector<double>& value() const { return x_; }
  void set_value(std::vector<double> x);  // checkpoint restore

 private:
  OuNoiseOptions options_;
  std::vector<double> x_;
};

// Independent N(0, sigma^2) per component (Fujimoto et al. 2018).
std::vector<double> gaussian_noise(int size, double sigma, base::Rng& rng);

}  // namespace sdnav::nets
