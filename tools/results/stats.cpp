#include "tools/results/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/base/rng.h"

namespace sdnav::tools {
namespace {

void require_nonempty_finite(std::span<const double> xs, const char* what) {
  if (xs.empty()) throw std::runtime_error(std::string(what) + ": the sample must not be empty");
  for (double x : xs) {
    if (!std::isfinite(x)) {
      throw std::runtime_error(std::string(what) + ": every value must be finite, got " +
                               std::to_string(x));
    }
  }
}

std::vector<double> sorted_copy(std::span<const double> xs) {
  std::vector<double> v(xs.begin(), xs.end());
  std::sort(v.begin(), v.end());
  return v;
}

double quantile_of_sorted(const std::vector<double>& v, double q) {
  const double position = q * static_cast<double>(v.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, v.size() - 1);
  const double frac = position - static_cast<double>(below);
  return v[below] + frac * (v[above] - v[below]);
}

// Mean of the sorted values with weight w_i = overlap of [i, i+1) with [n/4, 3n/4).
double fractional_iqm(const std::vector<double>& v) {
  const double n = static_cast<double>(v.size());
  const double lo = 0.25 * n;
  const double hi = 0.75 * n;
  double sum = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double a = std::max(lo, static_cast<double>(i));
    const double b = std::min(hi, static_cast<double>(i + 1));
    if (b > a) sum += (b - a) * v[i];
  }
  return sum / (hi - lo);
}

double scipy_trim_mean(const std::vector<double>& v) {
  const std::size_t cut = v.size() / 4;  // int(0.25 * n), as scipy does
  double sum = 0.0;
  for (std::size_t i = cut; i < v.size() - cut; ++i) sum += v[i];
  return sum / static_cast<double>(v.size() - 2 * cut);
}

}  // namespace

Interval wilson_interval(std::int64_t successes, std::int64_t trials, double z) {
  if (trials <= 0) {
    throw std::runtime_error("wilson_interval: trials must be positive, got " +
                             std::to_string(trials));
  }
  if (successes < 0 || successes > trials) {
    throw std::runtime_error("wilson_interval: successes must be in [0, trials=" +
                             std::to_string(trials) + "], got " + std::to_string(successes));
  }
  if (!(z > 0.0) || !std::isfinite(z)) {
    throw std::runtime_error("wilson_interval: z must be positive, got " + std::to_string(z));
  }
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At 0/n and n/n the formula lands on the bound up to rounding: pin it exactly.
  const double lo = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  const double hi = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return {lo, hi};
}

Proportion proportion(std::int64_t successes, std::int64_t trials, double z) {
  const Interval ci = wilson_interval(successes, trials, z);
  return {successes, trials, static_cast<double>(successes) / static_cast<double>(trials), ci};
}

double mean(std::span<const double> xs) {
  require_nonempty_finite(xs, "mean");
  double sum = 0.0;
  for (double x : xs) sum += x;
  return sum / static_cast<double>(xs.size());
}

double sample_std(std::span<const double> xs) {
  const double m = mean(xs);
  if (xs.size() < 2) return 0.0;
  double ss = 0.0;
  for (double x : xs) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(xs.size() - 1));
}

double interquartile_mean(std::span<const double> xs, IqmMethod method) {
  require_nonempty_finite(xs, "interquartile_mean");
  const std::vector<double> v = sorted_copy(xs);
  return method == IqmMethod::kFractional ? fractional_iqm(v) : scipy_trim_mean(v);
}

double quantile(std::span<const double> xs, double q) {
  require_nonempty_finite(xs, "quantile");
  if (!(q >= 0.0 && q <= 1.0)) {
    throw std::runtime_error("quantile: q must be in [0, 1], got " + std::to_string(q));
  }
  return quantile_of_sorted(sorted_copy(xs), q);
}

Interval bootstrap_interval(std::span<const double> xs, const Statistic& statistic,
                            const BootstrapOptions& options) {
  require_nonempty_finite(xs, "bootstrap_interval");
  if (options.resamples < 1) {
    throw std::runtime_error("bootstrap_interval: resamples must be >= 1, got " +
                             std::to_string(options.resamples));
  }
  if (!(options.confidence > 0.0 && options.confidence < 1.0)) {
    throw std::runtime_error("bootstrap_interval: confidence must be in (0, 1), got " +
                             std::to_string(options.confidence));
  }
  base::SplitMix64 rng(options.seed);
  std::vector<double> resample(xs.size());
  std::vector<double> stats;
  stats.reserve(static_cast<std::size_t>(options.resamples));
  for (int r = 0; r < options.resamples; ++r) {
    for (double& value : resample) value = xs[rng.uniform_int(xs.size())];
    stats.push_back(statistic(resample));
  }
  std::sort(stats.begin(), stats.end());
  const double tail = 0.5 * (1.0 - options.confidence);
  return {quantile_of_sorted(stats, tail), quantile_of_sorted(stats, 1.0 - tail)};
}

SeedSummary summarize_seeds(std::span<const double> per_seed, const BootstrapOptions& options,
                            IqmMethod method) {
  SeedSummary s;
  s.n = static_cast<int>(per_seed.size());
  s.mean = mean(per_seed);
  s.std = sample_std(per_seed);
  s.iqm = interquartile_mean(per_seed, method);
  s.mean_ci = bootstrap_interval(per_seed, [](std::span<const double> v) { return mean(v); },
                                 options);
  s.iqm_ci = bootstrap_interval(
      per_seed, [method](std::span<const double> v) { return interquartile_mean(v, method); },
      options);
  return s;
}

}  // namespace sdnav::tools
