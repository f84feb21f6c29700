// The contract between the world and the agents: what the UAV observes and what it may do.
//
// Observation (20 floats) = [s_u (4), s_o (12), s_g (4)], every component normalised:
//   s_u  kInternal  [0]  speed v / max_speed                         in [0, 1]
//                   [1]  heading θ / π  (θ from the +x axis, wrapped to (-π, π])   in (-1, 1]
//                   [2]  climb rate ω / max_climb_rate                in [-1, 1]
//                   [3]  altitude z / ceiling                         in [0, 1]
//                   (the paper's s_u = [v, θ, ω] calls ω both "flight height" and its change;
//                    both are observed, since the ground is a hazard no range finder sees:
//                    docs/paper-notes.md, "Observation and reward")
//   s_o  kRanges    [4..15] range finder i: distance to the first hit / max_range  in [0, 1]
//                   (horizontal rays at the UAV's altitude, angles relative to the heading,
//                    see EnvConfig::range_finder_angles; 1 = nothing within range)
//   s_g  kTarget    [16] horizontal distance to the goal / target_distance_scale  (>= 0, not clipped)
//                   [17] vertical offset (goal z - z) / ceiling                    in [-1, 1]
//                   [18] bearing of the goal relative to the heading / π          in (-1, 1]
//                   [19] elevation angle of the goal atan2(dz, d_horizontal) / (π/2)  in [-1, 1]
// Action (3 floats in [-1, 1], clamped by the world): [speed change, heading change, climb-rate
// change], scaled by EnvConfig::max_speed_change, max_heading_change, max_climb_rate_change.
#pragma once

#include <array>

namespace sdnav::envs {

inline constexpr int kObservationSize = 20;
inline constexpr int kActionSize = 3;
inline constexpr int kRangeFinderCount = 12;

// A half-open index range [begin, end) of the observation vector.
struct Block {
  int begin;
  int end;
  constexpr int size() const { return end - begin; }
};

inline constexpr Block kInternal{0, 4};   // s_u
inline constexpr Block kRanges{4, 16};    // s_o
inline constexpr Block kTarget{16, 20};   // s_g

static_assert(kInternal.size() + kRanges.size() + kTarget.size() == kObservationSize);
static_assert(kRanges.size() == kRangeFinderCount);

using Observation = std::array<float, kObservationSize>;
using Action = std::array<float, kActionSize>;

// Indices of the action components.
inline constexpr int kSpeedChange = 0;
inline constexpr int kHeadingChange = 1;
inline constexpr int kClimbRateChange = 2;

}  // namespace sdnav::envs
