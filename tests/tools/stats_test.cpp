#include "tools/results/stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace sdnav::tools {
namespace {

// Wilson 95 % intervals as printed in Newcombe (1998), "Two-sided confidence intervals for the
// single proportion", Statistics in Medicine 17, Table I (method 3), and in standard tables.
struct WilsonCase {
  int successes, trials;
  double lo, hi;
};

TEST(WilsonInterval, MatchesPublishedTables) {
  const WilsonCase cases[] = {
      {81, 263, 0.2553, 0.3662}, {15, 148, 0.0624, 0.1605}, {0, 20, 0.0, 0.1611},
      {1, 29, 0.0061, 0.1718},   {29, 29, 0.8830, 1.0},     {8, 10, 0.4902, 0.9433},
      {0, 10, 0.0, 0.2775},      {10, 10, 0.7225, 1.0},     {50, 100, 0.4038, 0.5962},
  };
  for (const auto& c : cases) {
    const Interval ci = wilson_interval(c.successes, c.trials);
    EXPECT_NEAR(ci.lo, c.lo, 5e-5) << c.successes << "/" << c.trials;
    EXPECT_NEAR(ci.hi, c.hi, 5e-5) << c.successes << "/" << c.trials;
  }
}

TEST(WilsonInterval, ExtremesArePinnedToTheBounds) {
  EXPECT_EQ(wilson_interval(0, 7).lo, 0.0);
  EXPECT_EQ(wilson_interval(7, 7).hi, 1.0);
}

TEST(WilsonInterval, LargerZWidensTheInterval) {
  const Interval z95 = wilson_interval(30, 60);
  const Interval z99 = wilson_interval(30, 60, 2.5758293035489);
  EXPECT_LT(z99.lo, z95.lo);
  EXPECT_GT(z99.hi, z95.hi);
  // 99 %: 30/60 -> [0.3422, 0.6578] by the closed form.
  EXPECT_NEAR(z99.lo, 0.3422, 1e-4);
  EXPECT_NEAR(z99.hi, 0.6578, 1e-4);
}

TEST(WilsonInterval, RejectsImpossibleCounts) {
  EXPECT_THROW(wilson_interval(1, 0), std::runtime_error);
  EXPECT_THROW(wilson_interval(-1, 10), std::runtime_error);
  EXPECT_THROW(wilson_interval(11, 10), std::runtime_error);
  EXPECT_THROW(wilson_interval(5, 10, 0.0), std::runtime_error);
}

TEST(Proportion, CarriesRateAndInterval) {
  const Proportion p = proportion(8, 10);
  EXPECT_DOUBLE_EQ(p.rate, 0.8);
  EXPECT_NEAR(p.ci.lo, 0.4902, 5e-5);
  EXPECT_EQ(p.trials, 10);
}

TEST(SeedStatistics, MeanAndSampleStd) {
  const std::vector<double> xs = {2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(mean(xs), 5.0);
  // Sum of squares 32, n - 1 = 7.
  EXPECT_DOUBLE_EQ(sample_std(xs), std::sqrt(32.0 / 7.0));
  EXPECT_EQ(sample_std(std::vector<double>{3.0}), 0.0);
  EXPECT_THROW(mean(std::vector<double>{}), std::runtime_error);
  EXPECT_THROW(mean(std::vector<double>{1.0, NAN}), std::runtime_error);
}

TEST(InterquartileMean, MultipleOfFourIsTheMeanOfTheMiddleHalf) {
  const std::vector<double> xs = {100, 1, 3, 2, 4, 5, 6, -50};  // sorted: -50 1 2 3 4 5 6 100
  EXPECT_DOUBLE_EQ(interquartile_mean(xs), 3.5);                // (2+3+4+5)/4
  EXPECT_DOUBLE_EQ(interquartile_mean(xs, IqmMethod::kScipyTrimMean), 3.5);
}

TEST(InterquartileMean, TenSeedsWeightTheBoundaryHalf) {
  const std::vector<double> xs = {256, 0, 128, 1, 64, 2, 32, 4, 16, 8};
  // Fractional: 2.5 observations cut at each end -> (0.5*2 + 4+8+16+32 + 0.5*64) / 5.
  EXPECT_DOUBLE_EQ(interquartile_mean(xs), 93.0 / 5.0);
  // scipy.stats.trim_mean(xs, 0.25) cuts int(2.5) = 2 at each end -> mean(2..64) = 126/6.
  EXPECT_DOUBLE_EQ(interquartile_mean(xs, IqmMethod::kScipyTrimMean), 21.0);
}

TEST(InterquartileMean, NineValuesAsInTheTextbookExample) {
  // n = 9: 2.25 cut at each end -> (0.75*5 + 7 + 9 + 11 + 0.75*13) / 4.5 = 9 (symmetric), and an
  // asymmetric variant where the top boundary weight shows: replace 13 by 22.
  const std::vector<double> xs = {1, 3, 5, 7, 9, 11, 22, 15, 17};  // sorted ... 11 15 17 22
  EXPECT_DOUBLE_EQ(interquartile_mean(xs), (0.75 * 5 + 7 + 9 + 11 + 0.75 * 15) / 4.5);
  EXPECT_DOUBLE_EQ(interquartile_mean(xs, IqmMethod::kScipyTrimMean),
                   (5.0 + 7 + 9 + 11 + 15) / 5.0);
}

TEST(Quantile, MatchesNumpyLinear) {
  const std::vector<double> xs = {4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(quantile(xs, 0.25), 1.75);  // np.percentile([1,2,3,4], 25)
  EXPECT_DOUBLE_EQ(quantile(xs, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(xs, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(xs, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile(xs, 0.9), 3.7);
  EXPECT_THROW(quantile(xs, 1.5), std::runtime_error);
}

TEST(Bootstrap, ConstantSampleHasAPointInterval) {
  const std::vector<double> xs(7, 0.25);
  const Interval ci =
      bootstrap_interval(xs, [](std::span<const double> v) { return mean(v); }, {500, 0.95, 3});
  EXPECT_DOUBLE_EQ(ci.lo, 0.25);
  EXPECT_DOUBLE_EQ(ci.hi, 0.25);
}

TEST(Bootstrap, TwoPointSampleSpansBothOutcomes) {
  // Resample means of {0, 1} are 0, 0.5, 1 with probability 1/4, 1/2, 1/4: the 2.5 % and
  // 97.5 % quantiles are the extremes.
  const std::vector<double> xs = {0.0, 1.0};
  const Interval ci =
      bootstrap_interval(xs, [](std::span<const double> v) { return mean(v); }, {4000, 0.95, 11});
  EXPECT_DOUBLE_EQ(ci.lo, 0.0);
  EXPECT_DOUBLE_EQ(ci.hi, 1.0);
  // At 40 % coverage both quantiles fall inside the central half-mass at 0.5.
  const Interval narrow =
      bootstrap_interval(xs, [](std::span<const double> v) { return mean(v); }, {4000, 0.4, 11});
  EXPECT_DOUBLE_EQ(narrow.lo, 0.5);
  EXPECT_DOUBLE_EQ(narrow.hi, 0.5);
}

TEST(Bootstrap, MeanIntervalApproachesTheNormalTheory) {
  // 200 values of a deterministic, roughly uniform sequence on [0, 1): the bootstrap interval
  // of the mean is close to mean ± 1.96 s / sqrt(n).
  std::vector<double> xs;
  for (int i = 0; i < 200; ++i) xs.push_back(std::fmod(i * 0.6180339887498949, 1.0));
  const double m = mean(xs);
  const double se = sample_std(xs) / std::sqrt(200.0);
  const Interval ci =
      bootstrap_interval(xs, [](std::span<const double> v) { return mean(v); }, {4000, 0.95, 5});
  EXPECT_NEAR(ci.lo, m - kZ95 * se, 0.15 * kZ95 * se);
  EXPECT_NEAR(ci.hi, m + kZ95 * se, 0.15 * kZ95 * se);
}

TEST(Bootstrap, SameSeedSameIntervalOtherSeedOtherInterval) {
  const std::vector<double> xs = {0.91, 0.72, 0.88, 0.95, 0.60, 0.83, 0.79, 0.97, 0.86, 0.70};
  const auto iqm = [](std::span<const double> v) { return interquartile_mean(v); };
  const Interval a = bootstrap_interval(xs, iqm, {1000, 0.95, 42});
  const Interval b = bootstrap_interval(xs, iqm, {1000, 0.95, 42});
  const Interval c = bootstrap_interval(xs, iqm, {1000, 0.95, 43});
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_TRUE(a.lo != c.lo || a.hi != c.hi);
  EXPECT_LT(a.lo, interquartile_mean(xs));
  EXPECT_GT(a.hi, interquartile_mean(xs));
}

TEST(Bootstrap, RejectsBadOptions) {
  const std::vector<double> xs = {1, 2, 3};
  const auto m = [](std::span<const double> v) { return mean(v); };
  EXPECT_THROW(bootstrap_interval(xs, m, {0, 0.95, 1}), std::runtime_error);
  EXPECT_THROW(bootstrap_interval(xs, m, {100, 1.0, 1}), std::runtime_error);
  EXPECT_THROW(bootstrap_interval(std::vector<double>{}, m, {}), std::runtime_error);
}

TEST(SummarizeSeeds, CombinesEverySummary) {
  const std::vector<double> xs = {0.5, 0.6, 0.7, 0.8};
  const SeedSummary s = summarize_seeds(xs, {500, 0.95, 9});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 0.65);
  EXPECT_NEAR(s.std, std::sqrt(0.05 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.iqm, 0.65);
  EXPECT_LE(s.mean_ci.lo, s.mean);
  EXPECT_GE(s.mean_ci.hi, s.mean);
  EXPECT_GE(s.iqm_ci.lo, 0.5);
  EXPECT_LE(s.iqm_ci.hi, 0.8);
}

}  // namespace
}  // namespace sdnav::tools
