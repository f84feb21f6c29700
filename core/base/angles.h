// Angles in radians.
#pragma once

#include <cmath>
#include <numbers>

namespace sdnav::base {

// `a` wrapped to (-pi, pi]; 0 for a non-finite input (which would otherwise stay NaN).
inline double wrap_angle(double a) {
  constexpr double kPi = std::numbers::pi;
  if (!std::isfinite(a)) return 0.0;
  if (std::abs(a) > 3.0 * kPi) a = std::remainder(a, 2.0 * kPi);  // rare: only far-off inputs
  while (a > kPi) a -= 2.0 * kPi;
  while (a <= -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace sdnav::base
