// The straight and apf controllers (nets/controllers/baselines.h), their settings and the factory.
#include "nets/controllers/baselines.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "core/base/angles.h"
#include "core/base/json_file.h"
#include "core/base/settings.h"
#include "nets/controllers/controller_registry.h"
#include "nets/controllers/flight.h"
#include "nets/controllers/wall_follower.h"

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

constexpr SettingRange kAngleDegrees = SettingRange::left_open(0, 180).in_units("deg");

const auto visit_wall_follower = [](auto& s, auto& v) {
  visit_apf(s, v);
  v("stuck_steps", s.stuck_steps, SettingRange::at_least(1));
  v("progress_distance", s.progress_distance, kPositiveMetres);
  v("follow_distance", s.follow_distance, kPositiveMetres);
  v("follow_speed", s.follow_speed, kPositive.in_units("m/step"));
  v("corner_speed", s.corner_speed, kPositive.in_units("m/step"));
  v("steering_gain", s.steering_gain, kAtLeastZero);
  v("max_correction_deg", s.max_correction_deg, SettingRange::closed(0, 90).in_units("deg"));
  v("corridor_half_width", s.corridor_half_width, kPositiveMetres);
  v("front_clearance", s.front_clearance, kPositiveMetres);
  v("turn_step_deg", s.turn_step_deg, kAngleDegrees);
  v("side_view_deg", s.side_view_deg, SettingRange::closed(-90, 180).in_units("deg"));
  v("opening_ratio", s.opening_ratio, SettingRange::above(1));
  v("memory_steps", s.memory_steps, SettingRange::closed(0, 1000));
  v("leave_margin", s.leave_margin, kMetresAtLeastZero);
  v("leave_clearance", s.leave_clearance, kMetresAtLeastZero);
  v("leave_free_min", s.leave_free_min, kMetresAtLeastZero);
  v("edge_run_length", s.edge_run_length, kPositiveMetres);
  v("corner_angle_deg", s.corner_angle_deg, kAngleDegrees);
  v("corner_leg_min", s.corner_leg_min, kMetresAtLeastZero);
  v("round_turns", s.round_turns, kPositive);
  v("follow_budget_steps", s.follow_budget_steps, SettingRange::at_least(1));
};

void validate_flight(const FlightSettings& s, const std::string& section) {
  base::check_setting_ranges(section, s, visit_flight);
}

void validate_apf(const ApfSettings& s) {
  base::check_setting_ranges("apf", s, visit_apf);
  base::require_setting(s.slow_distance > s.stop_distance, "apf.slow_distance", "> apf.stop_distance",
                        base::setting_value_text(s.slow_distance));
}

}  // namespace

void validate_wall_follower(const WallFollowerSettings& s) {
  base::check_setting_ranges("wallfollow", s, visit_wall_follower);
  base::require_setting(s.slow_distance > s.stop_distance, "wallfollow.slow_distance", "> wallfollow.stop_distance",
                        base::setting_value_text(s.slow_distance));
}

namespace {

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
    return {{"kind", "controller"},
            {"name", "straight"},
            {"settings", BaselineSettings{s_, {}, {}}.to_json()["straight"]}};
  }

 private:
  StraightSettings s_;
  envs::EnvConfig env_;
  Flight flight_;
};

// ---- apf ----------------------------------------------------------------------------------------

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
    return {{"kind", "controller"}, {"name", "apf"}, {"settings", BaselineSettings{{}, s_, {}}.to_json()["apf"]}};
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
  return {{"straight", base::settings_to_json(straight, visit_flight)},
          {"apf", base::settings_to_json(apf, visit_apf)},
          {"wallfollow", base::settings_to_json(wall_follower, visit_wall_follower)}};
}

BaselineSettings BaselineSettings::from_json(const nlohmann::json& j) {
  BaselineSettings s;
  base::SettingsReader top(j, "baselines");
  // Each controller's keys are named by its own section ("apf.min_speed"), as validate() names them.
  base::load_settings(top.child("straight"), "straight", s.straight, visit_flight);
  base::load_settings(top.child("apf"), "apf", s.apf, visit_apf);
  base::load_settings(top.child("wallfollow"), "wallfollow", s.wall_follower, visit_wall_follower);
  top.finish();
  s.validate();
  return s;
}

void BaselineSettings::validate() const {
  validate_flight(straight, "straight");
  validate_apf(apf);
  validate_wall_follower(wall_follower);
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

// The registry's built-in entries (nets/controllers/controller_registry.h), with the tuned settings that are
// also data/configs/baselines.json's. Colours: Tableau-10 without its red and green (those mark
// start and goal in figures), gold for the follower (none of the figures' fallback colours).
std::vector<Controller> builtin_controllers() {
  return {
      {"straight", "Straight", 0x8C564B, [](const envs::EnvConfig& env) { return make_straight_policy({}, env); }},
      {"apf", "APF", 0x17BECF, [](const envs::EnvConfig& env) { return make_apf_policy({}, env); }},
      {"wallfollow", "Wall-follower", 0xE7BA52,
       [](const envs::EnvConfig& env) { return make_wall_follower_policy({}, env); }},
  };
}

}  // namespace sdnav::nets
