// The contract between the world and the agents: what the UAV observes and what it may do.
//
// Observation (20 floats) = [s_u (4), s_o (12), s_g (4)], every component normalised:
//   s_u  kInternal  kSpeed         speed v / max_speed                         in [0, 1]
//                   kHeading       heading θ / π  (θ from the +x axis, wrapped to (-π, π])   in (-1, 1]
//                   kClimbRate     climb rate ω / max_climb_rate                in [-1, 1]
//                   kAltitude      altitude z / ceiling                         in [0, 1]
//                   (the paper's s_u = [v, θ, ω] calls ω both "flight height" and its change;
//                    both are observed, since the ground is a hazard no range finder sees:
//                    docs/paper-notes.md, "Observation and reward")
//   s_o  kRanges    kFirstRange+i  range finder i: distance to the first hit / max_range  in [0, 1]
//                   (horizontal rays at the UAV's altitude, angles relative to the heading,
//                    see EnvConfig::range_finder_angles; 1 = nothing within range)
//   s_g  kTarget    kGoalDistance  horizontal distance to the goal / target_distance_scale
//                                  in [0, max_goal_distance / target_distance_scale]
//                   kGoalDz        vertical offset (goal z - z) / ceiling                    in [-1, 1]
//                   kGoalBearing   bearing of the goal relative to the heading / π          in (-1, 1]
//                   kGoalElevation elevation angle of the goal atan2(dz, d_horizontal) / (π/2)  in [-1, 1]
// encode() is the only place that normalises these entries and decode() the only place that reads
// them back in metres and radians, so the world and the controllers cannot disagree on an offset
// or a scale. encode() clamps every entry into observation_bounds() (closed intervals, the Python
// module's observation_space): a collision's last position may lie a rounding error past the
// ground (altitude -1e-17), and a Gymnasium user checks every observation against its space.
// The goal distance is bounded because an episode ends once the UAV is farther than
// stray_distance from the goal: an observation before that shows at most stray_distance, the one
// of the step that strays at most one step (max_speed) more. Only a start farther than that from
// its goal (a task that strays at its first step) is clamped.
//
// Action (3 floats in [-1, 1], clamped by the world): [speed change, heading change, climb-rate
// change], scaled by EnvConfig::max_speed_change, max_heading_change, max_climb_rate_change.
#pragma once

#include <array>

namespace sdnav::envs {

inline constexpr int kObservationSize = 20;
inline constexpr int kActionSize = 3;
inline constexpr int kRangeFinderCount = 12;

// The index of each observation entry.
inline constexpr int kSpeed = 0;
inline constexpr int kHeading = 1;
inline constexpr int kClimbRate = 2;
inline constexpr int kAltitude = 3;
inline constexpr int kFirstRange = 4;  // range finder i is entry kFirstRange + i
inline constexpr int kGoalDistance = kFirstRange + kRangeFinderCount;
inline constexpr int kGoalDz = kGoalDistance + 1;
inline constexpr int kGoalBearing = kGoalDistance + 2;
inline constexpr int kGoalElevation = kGoalDistance + 3;

// A half-open index range [begin, end) of the observation vector.
struct Block {
  int begin;
  int end;
  constexpr int size() const { return end - begin; }
};

inline constexpr Block kInternal{kSpeed, kAltitude + 1};                           // s_u
inline constexpr Block kRanges{kFirstRange, kFirstRange + kRangeFinderCount};     // s_o
inline constexpr Block kTarget{kGoalDistance, kGoalElevation + 1};                // s_g

static_assert(kInternal.end == kRanges.begin && kRanges.end == kTarget.begin);
static_assert(kInternal.size() + kRanges.size() + kTarget.size() == kObservationSize);
static_assert(kRanges.size() == kRangeFinderCount);

using Observation = std::array<float, kObservationSize>;
using Action = std::array<float, kActionSize>;

// The world's settings that give the normalised entries their meaning (EnvConfig has them:
// observation_scales() in envs/env_config.h).
struct ObservationScales {
  double max_speed = 0;              // m/step
  double max_climb_rate = 0;         // m/step
  double ceiling = 0;                // m: altitude and Δz
  double max_range = 0;              // m, of the range finders
  double target_distance_scale = 0;  // m
  double max_goal_distance = 0;      // m: the farthest horizontal goal distance observed (see above)
  bool operator==(const ObservationScales&) const = default;
};

// The closed interval [low[i], high[i]] of every entry, as documented above.
struct ObservationBounds {
  Observation low, high;
};
ObservationBounds observation_bounds(const ObservationScales& scales);

// What the UAV observes, in the world's units.
struct ObservationFields {
  double speed = 0;           // m/step
  double heading = 0;         // rad from the +x axis, in (-π, π]
  double climb_rate = 0;      // m/step (ω)
  double altitude = 0;        // m (z)
  std::array<double, kRangeFinderCount> ranges{};  // m
  double goal_distance = 0;   // m, horizontal
  double goal_dz = 0;         // m, goal altitude - own altitude
  double goal_bearing = 0;    // rad, relative to the heading, positive to the left
  double goal_elevation = 0;  // rad, atan2(goal_dz, goal_distance)
};

// The normalised observation, every entry clamped into observation_bounds(scales).
Observation encode(const ObservationFields& fields, const ObservationScales& scales);
// The inverse of encode, up to float rounding (and the clamping).
ObservationFields decode(const Observation& observation, const ObservationScales& scales);

// Indices of the action components.
inline constexpr int kSpeedChange = 0;
inline constexpr int kHeadingChange = 1;
inline constexpr int kClimbRateChange = 2;

}  // namespace sdnav::envs
