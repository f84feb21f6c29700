// The observation's named entries, its encoder and its decoder (envs/observation.h).
#include "envs/observation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "envs/env_config.h"

namespace sdnav::envs {
namespace {

constexpr double kPi = std::numbers::pi;

ObservationFields some_fields() {
  ObservationFields f;
  f.speed = 12.5;
  f.heading = -2.0;
  f.climb_rate = -3.0;
  f.altitude = 80.0;
  for (int i = 0; i < kRangeFinderCount; ++i) f.ranges[i] = 10.0 + 7.0 * i;
  f.goal_distance = 900.0;
  f.goal_dz = -30.0;
  f.goal_bearing = 0.75;
  f.goal_elevation = std::atan2(-30.0, 900.0);
  return f;
}

TEST(Observation, EveryEntryHasOneNameInItsBlock) {
  EXPECT_EQ(kInternal.begin, kSpeed);
  EXPECT_EQ(kInternal.end, kAltitude + 1);
  EXPECT_EQ(kRanges.begin, kFirstRange);
  EXPECT_EQ(kTarget.begin, kGoalDistance);
  EXPECT_EQ(kTarget.end, kGoalElevation + 1);
  EXPECT_EQ(kTarget.end, kObservationSize);
}

TEST(Observation, EncodeNormalisesEachEntryByItsScale) {
  const EnvConfig c;
  const Observation o = encode(some_fields(), c.observation_scales());
  EXPECT_FLOAT_EQ(o[kSpeed], float(12.5 / c.max_speed));
  EXPECT_FLOAT_EQ(o[kHeading], float(-2.0 / kPi));
  EXPECT_FLOAT_EQ(o[kClimbRate], float(-3.0 / c.max_climb_rate));
  EXPECT_FLOAT_EQ(o[kAltitude], float(80.0 / c.ceiling));
  EXPECT_FLOAT_EQ(o[kFirstRange + 2], float(24.0 / c.range_finder_max_range));
  EXPECT_FLOAT_EQ(o[kGoalDistance], float(900.0 / c.target_distance_scale));
  EXPECT_FLOAT_EQ(o[kGoalDz], float(-30.0 / c.ceiling));
  EXPECT_FLOAT_EQ(o[kGoalBearing], float(0.75 / kPi));
  EXPECT_FLOAT_EQ(o[kGoalElevation], float(std::atan2(-30.0, 900.0) / (kPi / 2)));
}

TEST(Observation, DecodeInvertsEncodeUpToFloatRounding) {
  const ObservationScales scales = EnvConfig{}.observation_scales();
  const ObservationFields f = some_fields();
  const ObservationFields back = decode(encode(f, scales), scales);
  auto near = [](double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b)); };
  EXPECT_TRUE(near(back.speed, f.speed));
  EXPECT_TRUE(near(back.heading, f.heading));
  EXPECT_TRUE(near(back.climb_rate, f.climb_rate));
  EXPECT_TRUE(near(back.altitude, f.altitude));
  for (int i = 0; i < kRangeFinderCount; ++i) EXPECT_TRUE(near(back.ranges[i], f.ranges[i])) << i;
  EXPECT_TRUE(near(back.goal_distance, f.goal_distance));
  EXPECT_TRUE(near(back.goal_dz, f.goal_dz));
  EXPECT_TRUE(near(back.goal_bearing, f.goal_bearing));
  EXPECT_TRUE(near(back.goal_elevation, f.goal_elevation));
}

TEST(Observation, BoundsAreTheDocumentedRanges) {
  const EnvConfig c;
  const ObservationBounds b = observation_bounds(c.observation_scales());
  for (int i : {kSpeed, kAltitude}) EXPECT_EQ(std::pair(b.low[i], b.high[i]), std::pair(0.0f, 1.0f)) << i;
  for (int i : {kHeading, kClimbRate, kGoalDz, kGoalBearing, kGoalElevation})
    EXPECT_EQ(std::pair(b.low[i], b.high[i]), std::pair(-1.0f, 1.0f)) << i;
  for (int i = kRanges.begin; i < kRanges.end; ++i) EXPECT_EQ(std::pair(b.low[i], b.high[i]), std::pair(0.0f, 1.0f)) << i;
  EXPECT_EQ(b.low[kGoalDistance], 0.0f);
  // An episode ends past stray_distance: no observation shows more than one step beyond it.
  EXPECT_EQ(b.high[kGoalDistance], static_cast<float>((c.stray_distance + c.max_speed) / c.target_distance_scale));
  EXPECT_TRUE(std::isfinite(b.high[kGoalDistance]));
}

// A ground collision stops the UAV a rounding error below z = 0; its observation is still in bounds.
TEST(Observation, EveryEntryIsClampedIntoItsBounds) {
  const ObservationScales scales = EnvConfig{}.observation_scales();
  ObservationFields f = some_fields();
  f.altitude = -1e-17;
  EXPECT_EQ(encode(f, scales)[kAltitude], 0.0f);
  f.speed = scales.max_speed * (1 + 1e-9);
  f.climb_rate = -scales.max_climb_rate * 2;
  f.ranges[3] = scales.max_range * 1.5;
  f.goal_distance = -1e-12;
  const Observation o = encode(f, scales);
  EXPECT_EQ(o[kSpeed], 1.0f);
  EXPECT_EQ(o[kClimbRate], -1.0f);
  EXPECT_EQ(o[kFirstRange + 3], 1.0f);
  EXPECT_EQ(o[kGoalDistance], 0.0f);
  // A goal up to the bound keeps its bare quotient; a start farther than that (a task that
  // strays at its first step) shows the bound.
  f.goal_distance = scales.max_goal_distance;
  const float bound = static_cast<float>(scales.max_goal_distance / scales.target_distance_scale);
  EXPECT_EQ(encode(f, scales)[kGoalDistance], bound);
  f.goal_distance = 50 * scales.max_goal_distance;
  EXPECT_EQ(encode(f, scales)[kGoalDistance], bound);
  f.goal_distance = 0.5 * scales.max_goal_distance;
  EXPECT_EQ(encode(f, scales)[kGoalDistance], static_cast<float>(f.goal_distance / scales.target_distance_scale));
}

// The clamp changes nothing inside the bounds: an entry is the bare quotient's float.
TEST(Observation, EntriesInsideTheirBoundsAreTheBareQuotients) {
  const ObservationScales scales = EnvConfig{}.observation_scales();
  for (double altitude : {0.0, 1e-300, 75.0, scales.ceiling}) {
    ObservationFields f = some_fields();
    f.altitude = altitude;
    EXPECT_EQ(encode(f, scales)[kAltitude], static_cast<float>(altitude / scales.ceiling)) << altitude;
  }
}

TEST(Observation, VerticalOffsetIsClippedToTheUnitRange) {
  ObservationFields f = some_fields();
  const EnvConfig c;
  f.goal_dz = 3 * c.ceiling;
  EXPECT_EQ(encode(f, c.observation_scales())[kGoalDz], 1.0f);
  f.goal_dz = -3 * c.ceiling;
  EXPECT_EQ(encode(f, c.observation_scales())[kGoalDz], -1.0f);
}

}  // namespace
}  // namespace sdnav::envs
