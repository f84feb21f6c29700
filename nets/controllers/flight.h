// The flight envelope the non-learning controllers share (nets/controllers/baselines.h, nets/controllers/wall_follower.h):
// given a desired horizontal direction and a speed cap, the climb to cruise altitude, the speed
// limit, the stop above the goal and the descent onto it, as an action in the world's units; and
// the small plane-vector algebra their direction fields are written in.
#pragma once

#include <cmath>

#include "envs/env_config.h"
#include "envs/observation.h"
#include "nets/controllers/baselines.h"

namespace sdnav::nets {

// What a controller wants for the next step, in the world's units.
struct Command {
  double speed = 0;           // m/step
  double heading_change = 0;  // rad
  double climb = 0;           // m/step
};

// The fastest rate that can still be braked to zero over `distance` with `deceleration` per step,
// and never more than `distance` itself (no overshoot within one step).
double braking_rate(double distance, double deceleration);

// The climb rate, the speed limit and the stop above the goal, given a desired horizontal
// direction (relative to the heading) and a speed cap from the caller.
class Flight {
 public:
  Flight(const FlightSettings& s, const envs::EnvConfig& env) : s_(s), env_(env) {}

  // Still below the cruise altitude (observed, s_u) before the final approach: climb at the full
  // rate before flying on. The descent onto the goal is not a climb: it keeps its horizontal speed
  // to stay on the goal.
  bool climbing(const envs::ObservationFields& p) const {
    return !final_approach(p) && p.altitude < cruise_altitude() - 1.0;
  }
  bool final_approach(const envs::ObservationFields& p) const { return p.goal_distance < s_.descent_radius; }

  Command command(const envs::ObservationFields& p, double direction, double speed_cap) const;
  envs::Action to_action(const Command& c, const envs::ObservationFields& p) const;

  double cruise_altitude() const { return env_.ceiling - s_.cruise_below_ceiling; }

 private:
  const FlightSettings& s_;
  const envs::EnvConfig& env_;
};

// A vector in the horizontal plane (the body frame: x ahead, y to the left; or the world's).
struct Vec2 {
  double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double k, Vec2 a) { return {k * a.x, k * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double length(Vec2 a) { return std::hypot(a.x, a.y); }
inline double angle_of(Vec2 a) { return std::atan2(a.y, a.x); }
inline Vec2 unit_at(double angle) { return {std::cos(angle), std::sin(angle)}; }
inline Vec2 left_of(Vec2 a) { return {-a.y, a.x}; }

}  // namespace sdnav::nets
