// The range finders' fast path: 12 horizontal rays from one origin against one obstacle or the
// world's walls at once. Equivalent to ray_hit / ray_exit_rectangle with a horizontal unit
// direction (tests/envs/range_finder_test.cpp checks this), but it shares the per-obstacle work
// across the rays and skips the vertical slab, which for a horizontal ray is one comparison.
#pragma once

#include <array>

#include "envs/geometry.h"
#include "envs/observation.h"

namespace sdnav::envs {

using Ranges = std::array<double, kRangeFinderCount>;

// Unit horizontal directions of the rays in the world frame.
struct RayFan {
  std::array<double, kRangeFinderCount> dx{}, dy{};
  // Rays at `angles` relative to a heading whose cosine and sine are given.
  static RayFan rotated(const std::array<double, kRangeFinderCount>& angle_cos,
                        const std::array<double, kRangeFinderCount>& angle_sin, double heading_cos, double heading_sin);
};

// Shortens ranges[i] to the distance from p along ray i to the obstacle where that is nearer.
// An obstacle lower than p.z is invisible; p inside the obstacle gives 0 on every ray.
void cast_fan(const Obstacle& obstacle, Vec3 p, const RayFan& fan, Ranges& ranges);

// The same for the inside of the walls of [0, size_x] x [0, size_y].
void cast_fan_to_walls(double size_x, double size_y, Vec3 p, const RayFan& fan, Ranges& ranges);

}  // namespace sdnav::envs
