// Evaluation statistics: binomial intervals for mission outcomes and summaries across seeds.
//
// Rates over missions (success, collision, stray) get Wilson score intervals. Results across
// training seeds get mean ± sample std and the interquartile mean (IQM) with a percentile
// bootstrap interval, following Agarwal et al. 2021, "Deep RL at the Edge of the Statistical
// Precipice", so a claim "A beats B" carries its uncertainty.
//
// Every random draw comes from base::SplitMix64 (core/base/rng.h), which turns raw 64-bit draws
// into indices with integer arithmetic only (never std::*_distribution), so a bootstrap interval is
// the same on every standard library.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace sdnav::tools {

// The two-sided 95 % normal quantile, z_{0.975}.
inline constexpr double kZ95 = 1.959963984540054;

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

// A binomial proportion with its Wilson score interval.
struct Proportion {
  std::int64_t successes = 0;
  std::int64_t trials = 0;
  double rate = 0.0;
  Interval ci;
};

// Wilson score interval for `successes` out of `trials` (Wilson 1927; Newcombe 1998, method 3).
// Unlike the normal approximation it stays inside [0, 1] and is not degenerate at 0/n or n/n.
// Throws when trials <= 0, successes < 0, successes > trials or z <= 0.
Interval wilson_interval(std::int64_t successes, std::int64_t trials, double z = kZ95);
Proportion proportion(std::int64_t successes, std::int64_t trials, double z = kZ95);

// Arithmetic mean; throws on an empty sample or a non-finite value.
double mean(std::span<const double> xs);
// Sample standard deviation (divisor n - 1); 0 for a single value.
double sample_std(std::span<const double> xs);

// How the interquartile mean treats a sample whose size is not a multiple of 4.
enum class IqmMethod {
  // The exact middle 50 % of the empirical distribution: n/4 observations are cut from each end
  // and a boundary observation that is only partly inside is weighted by the part that is
  // inside (the textbook IQM). Default, because it uses every seed of a 10-seed study.
  kFractional,
  // scipy.stats.trim_mean(x, 0.25): cut floor(n/4) observations from each end and average the
  // rest with equal weight. This is what the rliable library computes (metrics.aggregate_iqm).
  kScipyTrimMean,
};

// Interquartile mean; both methods agree when n is a multiple of 4. Throws on an empty sample.
double interquartile_mean(std::span<const double> xs, IqmMethod method = IqmMethod::kFractional);

// Quantile of a sample by linear interpolation between order statistics (numpy's default
// "linear" method, Hyndman & Fan type 7). q in [0, 1]; the sample need not be sorted.
double quantile(std::span<const double> xs, double q);

struct BootstrapOptions {
  int resamples = 2000;      // number of bootstrap resamples
  double confidence = 0.95;  // two-sided coverage of the percentile interval
  std::uint64_t seed = 0;    // the resampling generator's seed
};

using Statistic = std::function<double(std::span<const double>)>;

// Percentile bootstrap interval of `statistic` (Efron 1979): resample the n values with
// replacement `resamples` times, take the (1 - c)/2 and (1 + c)/2 quantiles of the statistic.
// Throws on an empty sample, resamples < 1 or confidence outside (0, 1).
Interval bootstrap_interval(std::span<const double> xs, const Statistic& statistic,
                            const BootstrapOptions& options = {});

// One metric across training seeds.
struct SeedSummary {
  int n = 0;
  double mean = 0.0;
  double std = 0.0;  // sample std, n - 1
  double iqm = 0.0;
  Interval mean_ci;  // percentile bootstrap of the mean
  Interval iqm_ci;   // percentile bootstrap of the IQM
};

SeedSummary summarize_seeds(std::span<const double> per_seed, const BootstrapOptions& options = {},
                            IqmMethod method = IqmMethod::kFractional);

}  // namespace sdnav::tools
