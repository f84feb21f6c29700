// The shared flight envelope (nets/controllers/flight.h).
#include "nets/controllers/flight.h"

#include <algorithm>
#include <numbers>

#include "core/base/angles.h"

namespace sdnav::nets {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

float to_unit(double wanted_change, double max_change) {
  if (!(max_change > 0)) return 0.0f;
  const double a = wanted_change / max_change;
  return std::isfinite(a) ? static_cast<float>(std::clamp(a, -1.0, 1.0)) : 0.0f;
}

}  // namespace

double braking_rate(double distance, double deceleration) {
  return std::min(distance, std::sqrt(2.0 * deceleration * distance));
}

Command Flight::command(const envs::ObservationFields& p, double direction, double speed_cap) const {
  Command c;
  const double vertical_error = final_approach(p) ? p.goal_dz : cruise_altitude() - p.altitude;
  const double climb_brake = env_.max_climb_rate_change * s_.vertical_braking_margin;
  c.climb = std::copysign(std::min(env_.max_climb_rate, braking_rate(std::abs(vertical_error), climb_brake)),
                          vertical_error);
  if (climbing(p)) c.climb = env_.max_climb_rate;  // the ceiling hold stops it
  double speed = std::min({s_.cruise_speed, env_.max_speed, speed_cap,
                           braking_rate(p.goal_distance, env_.max_speed_change * s_.braking_margin)});
  if (climbing(p)) speed = std::min(speed, s_.climb_speed);
  if (std::abs(direction) > s_.turn_angle_deg * kDegree) speed = std::min(speed, s_.turn_speed);
  c.speed = std::max(0.0, speed);
  // Right above the goal the bearing is noise: keep the heading.
  c.heading_change = p.goal_distance > 0.5 ? direction : 0.0;
  return c;
}

envs::Action Flight::to_action(const Command& c, const envs::ObservationFields& p) const {
  envs::Action a;
  a[envs::kSpeedChange] = to_unit(c.speed - p.speed, env_.max_speed_change);
  a[envs::kHeadingChange] = to_unit(base::wrap_angle(c.heading_change), env_.max_heading_change);
  a[envs::kClimbRateChange] = to_unit(c.climb - p.climb_rate, env_.max_climb_rate_change);
  return a;
}

}  // namespace sdnav::nets
