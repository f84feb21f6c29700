// The observation's one encoder and its one decoder (envs/observation.h), side by side so that a
// scale changed in one is seen to change in the other.
#include "envs/observation.h"

#include <algorithm>
#include <numbers>

namespace sdnav::envs {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

ObservationBounds observation_bounds(const ObservationScales& s) {
  ObservationBounds b{};
  auto bound = [&](int entry, float low, float high) {
    b.low[entry] = low;
    b.high[entry] = high;
  };
  bound(kSpeed, 0, 1);
  bound(kHeading, -1, 1);
  bound(kClimbRate, -1, 1);
  bound(kAltitude, 0, 1);
  for (int i = 0; i < kRangeFinderCount; ++i) bound(kFirstRange + i, 0, 1);
  // The same division and cast as the entry's, so a distance up to the bound keeps its float.
  bound(kGoalDistance, 0, static_cast<float>(s.max_goal_distance / s.target_distance_scale));
  bound(kGoalDz, -1, 1);
  bound(kGoalBearing, -1, 1);
  bound(kGoalElevation, -1, 1);
  return b;
}

Observation encode(const ObservationFields& f, const ObservationScales& s) {
  Observation o{};
  o[kSpeed] = static_cast<float>(f.speed / s.max_speed);
  o[kHeading] = static_cast<float>(f.heading / kPi);
  o[kClimbRate] = static_cast<float>(f.climb_rate / s.max_climb_rate);
  o[kAltitude] = static_cast<float>(f.altitude / s.ceiling);
  for (int i = 0; i < kRangeFinderCount; ++i) o[kFirstRange + i] = static_cast<float>(f.ranges[i] / s.max_range);
  o[kGoalDistance] = static_cast<float>(f.goal_distance / s.target_distance_scale);
  o[kGoalDz] = static_cast<float>(f.goal_dz / s.ceiling);
  o[kGoalBearing] = static_cast<float>(f.goal_bearing / kPi);
  o[kGoalElevation] = static_cast<float>(f.goal_elevation / (kPi / 2));
  // After the cast, so that no entry can round past its bound either (float(x) of an x in
  // [-1, 1] stays in [-1, 1]: an entry already inside is left as it was).
  const ObservationBounds bounds = observation_bounds(s);
  for (int i = 0; i < kObservationSize; ++i) o[i] = std::clamp(o[i], bounds.low[i], bounds.high[i]);
  return o;
}

ObservationFields decode(const Observation& o, const ObservationScales& s) {
  ObservationFields f;
  f.speed = o[kSpeed] * s.max_speed;
  f.heading = o[kHeading] * kPi;
  f.climb_rate = o[kClimbRate] * s.max_climb_rate;
  f.altitude = o[kAltitude] * s.ceiling;
  for (int i = 0; i < kRangeFinderCount; ++i) f.ranges[i] = o[kFirstRange + i] * s.max_range;
  f.goal_distance = o[kGoalDistance] * s.target_distance_scale;
  f.goal_dz = o[kGoalDz] * s.ceiling;
  f.goal_bearing = o[kGoalBearing] * kPi;
  f.goal_elevation = o[kGoalElevation] * (kPi / 2);
  return f;
}

}  // namespace sdnav::envs
