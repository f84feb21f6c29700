// The straight and apf controllers (nets/baselines.h), their settings and the factory.
#include "nets/baselines.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "core/base/angles.h"
#include "core/base/number_text.h"
#include "core/base/settings_reader.h"

namespace sdnav::nets {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180.0;

// ---- settings ---------------------------------------------------------------------------------

// One list of (key, field) pairs serves reading and writing, so a setting is added in one place.
template <class Flight, class F>
void visit_flight(Flight& s, F&& f) {
  f("cruise_below_ceiling", s.cruise_below_ceiling);
  f("climb_speed", s.climb_speed);
  f("cruise_speed", s.cruise_speed);
  f("turn_angle_deg", s.turn_angle_deg);
  f("turn_speed", s.turn_speed);
  f("braking_margin", s.braking_margin);
  f("descent_radius", s.descent_radius);
  f("vertical_braking_margin", s.vertical_braking_margin);
}

template <class Apf, class F>
void visit_apf(Apf& s, F&& f) {
  visit_flight(s, f);
  f("attraction_gain", s.attraction_gain);
  f("influence_distance", s.influence_distance);
  f("repulsion_gain", s.repulsion_gain);
  f("tangential_gain", s.tangential_gain);
  f("release_steps", s.release_steps);
  f("goal_relief_distance", s.goal_relief_distance);
  f("slow_distance", s.slow_distance);
  f("stop_distance", s.stop_distance);
  f("min_speed", s.min_speed);
}

void validate_flight(const FlightSettings& s, const std::string& section) {
  auto key = [&](const char* name) { return section + "." + name; };
  base::require_setting(s.cruise_below_ceiling >= 0, key("cruise_below_ceiling"), ">= 0 m", base::short_text(s.cruise_below_ceiling));
  base::require_setting(s.climb_speed >= 0, key("climb_speed"), ">= 0 m/step", base::short_text(s.climb_speed));
  base::require_setting(s.cruise_speed > 0, key("cruise_speed"), "> 0 m/step", base::short_text(s.cruise_speed));
  base::require_setting(s.turn_angle_deg > 0 && s.turn_angle_deg <= 180, key("turn_angle_deg"), "in (0, 180]",
                  base::short_text(s.turn_angle_deg));
  base::require_setting(s.turn_speed >= 0, key("turn_speed"), ">= 0 m/step", base::short_text(s.turn_speed));
  base::require_setting(s.braking_margin > 0 && s.braking_margin <= 1, key("braking_margin"), "in (0, 1]",
                  base::short_text(s.braking_margin));
  base::require_setting(s.descent_radius > 0, key("descent_radius"), "> 0 m", base::short_text(s.descent_radius));
  base::require_setting(s.vertical_braking_margin > 0 && s.vertical_braking_margin <= 1, key("vertical_braking_margin"),
                  "in (0, 1]", base::short_text(s.vertical_braking_margin));
}

void validate_apf(const ApfSettings& s) {
  validate_flight(s, "apf");
  base::require_setting(s.attraction_gain > 0, "apf.attraction_gain", "> 0", base::short_text(s.attraction_gain));
  base::require_setting(s.influence_distance > 0, "apf.influence_distance", "> 0 m", base::short_text(s.influence_distance));
  base::require_setting(s.repulsion_gain >= 0, "apf.repulsion_gain", ">= 0", base::short_text(s.repulsion_gain));
  base::require_setting(s.tangential_gain >= 0, "apf.tangential_gain", ">= 0", base::short_text(s.tangential_gain));
  base::require_setting(s.release_steps >= 1, "apf.release_steps", ">= 1", base::short_text(s.release_steps));
  base::require_setting(s.goal_relief_distance > 0, "apf.goal_relief_distance", "> 0 m", base::short_text(s.goal_relief_distance));
  base::require_setting(s.stop_distance >= 0, "apf.stop_distance", ">= 0 m", base::short_text(s.stop_distance));
  base::require_setting(s.slow_distance > s.stop_distance, "apf.slow_distance", "> apf.stop_distance",
                  base::short_text(s.slow_distance));
  base::require_setting(s.min_speed >= 0, "apf.min_speed", ">= 0 m/step", base::short_text(s.min_speed));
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
  nlohmann::json a = nlohmann::json::object(), b = nlohmann::json::object();
  visit_flight(straight, [&](const char* key, const auto& v) { a[key] = v; });
  visit_apf(apf, [&](const char* key, const auto& v) { b[key] = v; });
  return {{"straight", a}, {"apf", b}};
}

BaselineSettings BaselineSettings::from_json(const nlohmann::json& j) {
  BaselineSettings s;
  base::SettingsReader top(j, "baselines");
  base::SettingsReader straight(top.child("straight"), "straight");
  visit_flight(s.straight, [&](const char* key, auto& v) { straight.read(key, v); });
  straight.finish();
  base::SettingsReader apf(top.child("apf"), "apf");
  visit_apf(s.apf, [&](const char* key, auto& v) { apf.read(key, v); });
  apf.finish();
  top.finish();
  s.validate();
  return s;
}

void BaselineSettings::validate() const {
  validate_flight(straight, "straight");
  validate_apf(apf);
}

BaselineSettings read_baseline_settings(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read baselines settings file " + path);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  return BaselineSettings::from_json(j);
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
