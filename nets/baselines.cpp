// The straight and apf controllers (nets/baselines.h), their settings and the factory.
#include "nets/baselines.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "core/base/angles.h"
#include "core/base/json_file.h"
#include "core/base/settings.h"

namespace sdnav::nets {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;

// ---- settings ---------------------------------------------------------------------------------

using base::SettingRange;

constexpr SettingRange kPositive = SettingRange::above(0);
constexpr SettingRange kAtLeastZero = SettingRange::at_least(0);
constexpr SettingRange kPositiveMetres = kPositive.in_units("m");
constexpr SettingRange kMetresAtLeastZero = kAtLeastZero.in_units("m");
constexpr SettingRange kSpeedAtLeastZero = kAtLeastZero.in_units("m/step");
constexpr SettingRange kMargin = SettingRange::left_open(0, 1);

// Every setting once, with its range (core/base/settings.h); apf's one rule between settings is
// in validate_apf().
const auto visit_flight = [](auto& s, auto& v) {
  v("cruise_below_ceiling", s.cruise_below_ceiling, kMetresAtLeastZero);
  v("climb_speed", s.climb_speed, kSpeedAtLeastZero);
  v("cruise_speed", s.cruise_speed, kPositive.in_units("m/step"));
  v("turn_angle_deg", s.turn_angle_deg, SettingRange::left_open(0, 180));
  v("turn_speed", s.turn_speed, kSpeedAtLeastZero);
  v("braking_margin", s.braking_margin, kMargin);
  v("descent_radius", s.descent_radius, kPositiveMetres);
  v("vertical_braking_margin", s.vertical_braking_margin, kMargin);
};

const auto visit_apf = [](auto& s, auto& v) {
  visit_flight(s, v);
  v("attraction_gain", s.attraction_gain, kPositive);
  v("influence_distance", s.influence_distance, kPositiveMetres);
  v("repulsion_gain", s.repulsion_gain, kAtLeastZero);
  v("tangential_gain", s.tangential_gain, kAtLeastZero);
  v("release_steps", s.release_steps, SettingRange::at_least(1));
  v("goal_relief_distance", s.goal_relief_distance, kPositiveMetres);
  v("slow_distance", s.slow_distance);
  v("stop_distance", s.stop_distance, kMetresAtLeastZero);
  v("min_speed", s.min_speed, kSpeedAtLeastZero);
};

void validate_flight(const FlightSettings& s, const std::string& section) {
  base::check_setting_ranges(section, s, visit_flight);
}

void validate_apf(const ApfSettings& s) {
  base::check_setting_ranges("apf", s, visit_apf);
  base::require_setting(s.slow_distance > s.stop_distance, "apf.slow_distance", "> apf.stop_distance",
                        base::setting_value_text(s.slow_distance));
}

// ---- shared flight logic ------------------------------------------------------------------------

// What a controller wants for the next step, in the world's units.
struct Command {
  double speed = 0;           // m/step
  double heading_change = 0;  // rad
  double climb = 0;           // m/step
};

float to_unit(double wanted_change, double max_change) {
  if (!(max_change > 0)) return 0.0f;
  const double a = wanted_change / max_change;
  return std::isfinite(a) ? static_cast<float>(std::clamp(a, -1.0, 1.0)) : 0.0f;
}

// The fastest rate that can still be braked to zero over `distance` with `deceleration` per step,
// and never more than `distance` itself (no overshoot within one step).
double braking_rate(double distance, double deceleration) {
  return std::min(distance, std::sqrt(2.0 * deceleration * distance));
}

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

  Command command(const envs::ObservationFields& p, double direction, double speed_cap) const {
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

  envs::Action to_action(const Command& c, const envs::ObservationFields& p) const {
    envs::Action a;
    a[envs::kSpeedChange] = to_unit(c.speed - p.speed, env_.max_speed_change);
    a[envs::kHeadingChange] = to_unit(base::wrap_angle(c.heading_change), env_.max_heading_change);
    a[envs::kClimbRateChange] = to_unit(c.climb - p.climb_rate, env_.max_climb_rate_change);
    return a;
  }

  double cruise_altitude() const { return env_.ceiling - s_.cruise_below_ceiling; }

 private:
  const FlightSettings& s_;
  const envs::EnvConfig& env_;
};

// ---- straight -----------------------------------------------------------------------------------

class StraightPolicy : public Policy {
 public:
  StraightPolicy(const StraightSettings& s, const envs::EnvConfig& env) : s_(s), env_(env), flight_(s_, env_) {}

  envs::Action act(const envs::Observation& observation) override {
    const envs::ObservationFields p = envs::decode(observation, env_.observation_scales());
    return flight_.to_action(flight_.command(p, p.goal_bearing, env_.max_speed), p);
  }
  void reset() override {}  // nothing carries over from one mission to the next
  std::string series() const override { return "straight"; }
  nlohmann::json describe() const override {
    return {{"kind", "controller"}, {"name", "straight"}, {"settings", BaselineSettings{s_, {}}.to_json()["straight"]}};
  }

 private:
  StraightSettings s_;
  envs::EnvConfig env_;
  Flight flight_;
};

// ---- apf ----------------------------------------------------------------------------------------

struct Vec2 {
  double x = 0, y = 0;
};
Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
Vec2 operator*(double k, Vec2 a) { return {k * a.x, k * a.y}; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double length(Vec2 a) { return std::hypot(a.x, a.y); }
Vec2 unit_at(double angle) { return {std::cos(angle), std::sin(angle)}; }
Vec2 left_of(Vec2 a) { return {-a.y, a.x}; }

class ApfPolicy : public Policy {
 public:
  ApfPolicy(const ApfSettings& s, const envs::EnvConfig& env) : s_(s), env_(env), flight_(s_, env_) {}

  envs::Action act(const envs::Observation& observation) override {
    const envs::ObservationFields p = envs::decode(observation, env_.observation_scales());
    const double direction = field_direction(p);
    return flight_.to_action(flight_.command(p, direction, speed_cap(p, direction)), p);
  }
  void reset() override {
    side_ = 0;
    quiet_steps_ = 0;
  }
  std::string series() const override { return "apf"; }
  nlohmann::json describe() const override {
    return {{"kind", "controller"}, {"name", "apf"}, {"settings", BaselineSettings{{}, s_}.to_json()["apf"]}};
  }

 private:
  // Body frame: x ahead, y to the left, as the ray angles and the bearing are given.
  double field_direction(const envs::ObservationFields& p) {
    const Vec2 goal = unit_at(p.goal_bearing);
    Vec2 repulsion;
    for (int i = 0; i < envs::kRangeFinderCount; ++i) {
      const double r = std::max(p.ranges[i], 1.0);
      if (r >= s_.influence_distance) continue;
      repulsion = repulsion + (-s_.repulsion_gain * (s_.influence_distance / r - 1.0)) *
                                  unit_at(env_.range_finder_angles[i]);
    }
    // Near the goal the field must not push the UAV off it (the goal may be 20 m from a wall).
    repulsion = std::min(1.0, p.goal_distance / s_.goal_relief_distance) * repulsion;
    const double push = length(repulsion);
    quiet_steps_ = push > 0 ? 0 : quiet_steps_ + 1;
    if (quiet_steps_ >= s_.release_steps) side_ = 0;

    Vec2 field = s_.attraction_gain * goal + repulsion;
    // The local minimum: the obstacle lies between the UAV and the goal, so attraction and
    // repulsion cancel. Slide along it on one side, chosen once and kept until the field is quiet.
    if (push > 0 && dot(repulsion, goal) < 0) {
      const Vec2 along = left_of((1.0 / push) * repulsion);
      if (side_ == 0) side_ = choose_side(p, along, goal);
      field = field + (side_ * s_.tangential_gain * push) * along;
    }
    if (length(field) < 1e-9) return p.goal_bearing;
    return std::atan2(field.y, field.x);
  }

  // The side whose tangent points more toward the goal; head-on, the side with more free space.
  int choose_side(const envs::ObservationFields& p, Vec2 along, Vec2 goal) const {
    const double toward = dot(along, goal);
    if (std::abs(toward) > 0.1) return toward > 0 ? 1 : -1;
    double left = 0, right = 0;
    for (int i = 0; i < envs::kRangeFinderCount; ++i) {
      const double s = std::sin(env_.range_finder_angles[i]);
      (s > 0 ? left : right) += std::abs(s) * p.ranges[i];
    }
    return left >= right ? 1 : -1;
  }

  // Slower as the clearance along the chosen direction (the rays within 45 degrees of it) shrinks.
  double speed_cap(const envs::ObservationFields& p, double direction) const {
    double clearance = env_.range_finder_max_range;
    for (int i = 0; i < envs::kRangeFinderCount; ++i)
      if (std::abs(base::wrap_angle(env_.range_finder_angles[i] - direction)) <= 45.0 * kDegree + 1e-9)
        clearance = std::min(clearance, p.ranges[i]);
    const double free = std::clamp((clearance - s_.stop_distance) / (s_.slow_distance - s_.stop_distance), 0.0, 1.0);
    return s_.min_speed + free * (std::max(s_.cruise_speed, s_.min_speed) - s_.min_speed);
  }

  ApfSettings s_;
  envs::EnvConfig env_;
  Flight flight_;
  int side_ = 0;  // +1 slide with the obstacle on the right (turning left), -1 the other way, 0 none
  int quiet_steps_ = 0;
};

}  // namespace

// ---- public -------------------------------------------------------------------------------------

nlohmann::json BaselineSettings::to_json() const {
  return {{"straight", base::settings_to_json(straight, visit_flight)}, {"apf", base::settings_to_json(apf, visit_apf)}};
}

BaselineSettings BaselineSettings::from_json(const nlohmann::json& j) {
  BaselineSettings s;
  base::SettingsReader top(j, "baselines");
  // Each controller's keys are named by its own section ("apf.min_speed"), as validate() names them.
  base::load_settings(top.child("straight"), "straight", s.straight, visit_flight);
  base::load_settings(top.child("apf"), "apf", s.apf, visit_apf);
  top.finish();
  s.validate();
  return s;
}

void BaselineSettings::validate() const {
  validate_flight(straight, "straight");
  validate_apf(apf);
}

BaselineSettings read_baseline_settings(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("cannot read baselines settings file " + path);
  return base::read_json_file_as(path, BaselineSettings::from_json);
}

std::unique_ptr<Policy> make_straight_policy(const StraightSettings& settings, const envs::EnvConfig& env) {
  validate_flight(settings, "straight");
  return std::make_unique<StraightPolicy>(settings, env);
}

std::unique_ptr<Policy> make_apf_policy(const ApfSettings& settings, const envs::EnvConfig& env) {
  validate_apf(settings);
  return std::make_unique<ApfPolicy>(settings, env);
}

std::unique_ptr<Policy> make_baseline_policy(const std::string& name, const envs::EnvConfig& env,
                                             const BaselineSettings& settings) {
  if (name == "straight") return make_straight_policy(settings.straight, env);
  if (name == "apf") return make_apf_policy(settings.apf, env);
  throw std::runtime_error("unknown policy '" + name + "' (known: straight, apf)");
}

std::unique_ptr<Policy> make_baseline_policy(const std::string& name, const envs::EnvConfig& env) {
  return make_baseline_policy(name, env, BaselineSettings{});
}

}  // namespace sdnav::nets
