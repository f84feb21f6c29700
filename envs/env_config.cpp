#include "envs/env_config.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace sdnav::envs {
namespace {

// One list of (key, field) pairs serves to_json, from_json and the unknown-key check, so a new
// setting is added in one place.
template <class Config, class Visitor>
void visit_fields(Config& c, Visitor&& f) {
  f("area_side", c.area_side);
  f("area_factor", c.area_factor);
  f("density", c.density);
  f("refresh_interval", c.refresh_interval);
  f("grid_period", c.grid_period);
  f("min_spacing", c.min_spacing);
  f("position_jitter", c.position_jitter);
  f("cylinder_radius", c.cylinder_radius);
  f("box_half_size", c.box_half_size);
  f("box_fraction", c.box_fraction);
  f("box_random_yaw", c.box_random_yaw);
  f("height_base", c.height_base);
  f("height_step", c.height_step);
  f("height_levels", c.height_levels);
  f("ceiling", c.ceiling);
  f("altitude_floor", c.altitude_floor);
  f("start_goal_altitude_min", c.start_goal_altitude_min);
  f("start_goal_altitude_max", c.start_goal_altitude_max);
  f("min_start_goal_distance", c.min_start_goal_distance);
  f("task_clearance", c.task_clearance);
  f("refresh_clearance", c.refresh_clearance);
  f("max_speed", c.max_speed);
  f("min_speed", c.min_speed);
  f("initial_speed", c.initial_speed);
  f("max_speed_change", c.max_speed_change);
  f("speed_action", c.speed_action);
  f("max_heading_change", c.max_heading_change);
  f("max_climb_rate", c.max_climb_rate);
  f("max_climb_rate_change", c.max_climb_rate_change);
  f("range_finder_count", c.range_finder_count);
  f("range_finder_max_range", c.range_finder_max_range);
  f("range_finder_angles", c.range_finder_angles);
  f("sense_boundary", c.sense_boundary);
  f("range_finder_beam_depth", c.range_finder_beam_depth);
  f("arrival_radius", c.arrival_radius);
  f("stray_distance", c.stray_distance);
  f("max_steps", c.max_steps);
  f("target_distance_scale", c.target_distance_scale);
  f("reward_mode", c.reward_mode);
  f("approach_distance", c.approach_distance);
  f("walls_in_obstacle_reward", c.walls_in_obstacle_reward);
  f("approach_exponent", c.approach_exponent);
  f("stray_penalty", c.stray_penalty);
  f("obstacle_penalty_scale", c.obstacle_penalty_scale);
  f("step_reward", c.step_reward);
  f("arrival_reward", c.arrival_reward);
  f("collision_reward", c.collision_reward);
}

[[noreturn]] void bad_value(std::string_view key, const nlohmann::json& value, std::string_view expected) {
  throw std::runtime_error("env config: '" + std::string(key) + "' must be " + std::string(expected) +
                           ", got " + value.dump());
}

void read(std::string_view key, const nlohmann::json& v, double& out) {
  if (!v.is_number()) bad_value(key, v, "a number");
  out = v.get<double>();
}
void read(std::string_view key, const nlohmann::json& v, int& out) {
  if (!v.is_number_integer()) bad_value(key, v, "an integer");
  out = v.get<int>();
}
void read(std::string_view key, const nlohmann::json& v, bool& out) {
  if (!v.is_boolean()) bad_value(key, v, "true or false");
  out = v.get<bool>();
}
void read(std::string_view key, const nlohmann::json& v, RewardMode& out) {
  if (!v.is_string()) bad_value(key, v, "\"shaped\" or \"sparse\"");
  out = reward_mode_from_string(v.get<std::string>());
}
void read(std::string_view key, const nlohmann::json& v, ApproachDistance& out) {
  if (!v.is_string()) bad_value(key, v, "\"3d\" or \"horizontal\"");
  out = approach_distance_from_string(v.get<std::string>());
}
void read(std::string_view key, const nlohmann::json& v, SpeedAction& out) {
  if (!v.is_string()) bad_value(key, v, "\"change\" or \"target\"");
  out = speed_action_from_string(v.get<std::string>());
}
void read(std::string_view key, const nlohmann::json& v, std::array<double, kRangeFinderCount>& out) {
  if (!v.is_array() || v.size() != out.size()) bad_value(key, v, "a list of 12 angles in radians");
  for (size_t i = 0; i < out.size(); ++i) {
    if (!v[i].is_number()) bad_value(key, v, "a list of 12 angles in radians");
    out[i] = v[i].get<double>();
  }
}

nlohmann::json write(double v) { return v; }
nlohmann::json write(int v) { return v; }
nlohmann::json write(bool v) { return v; }
nlohmann::json write(RewardMode v) { return std::string(to_string(v)); }
nlohmann::json write(ApproachDistance v) { return std::string(to_string(v)); }
nlohmann::json write(SpeedAction v) { return std::string(to_string(v)); }
nlohmann::json write(const std::array<double, kRangeFinderCount>& v) { return nlohmann::json(v); }

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void require(bool ok, std::string_view field, std::string_view rule, double value) {
  if (!ok)
    throw std::runtime_error("env config: '" + std::string(field) + "' " + std::string(rule) + ", got " +
                             number(value));
}

void require_in(const SettingRange& range, std::string_view field, double value) {
  if (!range.contains(value)) throw std::runtime_error(range.violation("env config: '" + std::string(field) + "'", number(value)));
}

}  // namespace

double EnvConfig::world_side() const { return area_side * std::sqrt(area_factor); }

EnvConfig EnvConfig::preset(std::string_view name) {
  EnvConfig c;
  if (name == "ENV-I") {
    c.density = 0.4;
  } else if (name == "ENV-II") {
    c.density = 0.8;
  } else if (name == "ENV-III") {
    c.density = 0.6;
    c.area_factor = 8.0;
  } else if (name == "ENV-IV") {
    c.density = 0.4;
    c.refresh_interval = 45;
  } else {
    std::string known;
    for (std::string_view p : kEnvPresets) known += (known.empty() ? "" : ", ") + std::string(p);
    throw std::runtime_error("unknown environment preset '" + std::string(name) + "' (known: " + known + ")");
  }
  return c;
}

nlohmann::json EnvConfig::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  visit_fields(*this, [&](const char* key, const auto& field) { j[key] = write(field); });
  return j;
}

EnvConfig EnvConfig::from_json(const nlohmann::json& j, EnvConfig base) {
  if (!j.is_object()) throw std::runtime_error("env config must be a JSON object, got " + j.dump());
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    visit_fields(base, [&](const char* name, auto& field) {
      if (key == name) {
        read(key, value, field);
        known = true;
      }
    });
    if (!known) throw std::runtime_error("env config: unknown key '" + key + "'");
  }
  base.validate();
  return base;
}

EnvConfig EnvConfig::from_json(const nlohmann::json& j) { return from_json(j, EnvConfig{}); }

void EnvConfig::validate() const {
  require(area_side > 0, "area_side", "must be > 0 m", area_side);
  require_in(kAreaFactorRange, "area_factor", area_factor);
  require_in(kDensityRange, "density", density);
  require_in(kRefreshIntervalRange, "refresh_interval", refresh_interval);
  require(grid_period > 0 && grid_period <= world_side(), "grid_period", "must be in (0, world side]",
          grid_period);
  require(cylinder_radius > 0, "cylinder_radius", "must be > 0 m", cylinder_radius);
  require(box_half_size > 0, "box_half_size", "must be > 0 m", box_half_size);
  const double footprint = std::max(cylinder_radius, box_half_size * (box_random_yaw ? std::sqrt(2.0) : 1.0));
  require(min_spacing <= grid_period, "min_spacing", "must be <= grid_period", min_spacing);
  require(2 * footprint < min_spacing, "min_spacing", "must exceed two obstacle footprint radii", min_spacing);
  require(position_jitter >= 0 && position_jitter <= (grid_period - min_spacing) / 2 + 1e-9, "position_jitter",
          "must be in [0, (grid_period - min_spacing) / 2]", position_jitter);
  require(box_fraction >= 0 && box_fraction <= 1, "box_fraction", "must be in [0, 1]", box_fraction);
  require(height_base + height_step > 0, "height_step", "must give obstacles a positive height", height_step);
  require(height_step >= 0, "height_step", "must be >= 0 m", height_step);
  require(height_levels >= 1, "height_levels", "must be >= 1", height_levels);
  require(ceiling > 0, "ceiling", "must be > 0 m", ceiling);
  require(altitude_floor >= 0 && altitude_floor <= start_goal_altitude_min, "altitude_floor",
          "must be in [0, start_goal_altitude_min]", altitude_floor);
  require(start_goal_altitude_min > 0, "start_goal_altitude_min", "must be above the ground (> 0 m)",
          start_goal_altitude_min);
  require(start_goal_altitude_max >= start_goal_altitude_min, "start_goal_altitude_max",
          "must be >= start_goal_altitude_min", start_goal_altitude_max);
  require(start_goal_altitude_max <= ceiling, "start_goal_altitude_max", "must be <= ceiling",
          start_goal_altitude_max);
  require(min_start_goal_distance >= 0 && min_start_goal_distance < world_side() * 0.9,
          "min_start_goal_distance", "must be in [0, 0.9 * world side)", min_start_goal_distance);
  require(task_clearance >= 0, "task_clearance", "must be >= 0 m", task_clearance);
  require(refresh_clearance >= 0, "refresh_clearance", "must be >= 0 m", refresh_clearance);
  require(max_speed > 0, "max_speed", "must be > 0 m/step", max_speed);
  require(min_speed >= 0 && min_speed <= max_speed, "min_speed", "must be in [0, max_speed]", min_speed);
  require(initial_speed >= min_speed && initial_speed <= max_speed, "initial_speed",
          "must be in [min_speed, max_speed]", initial_speed);
  require(max_speed_change >= 0, "max_speed_change", "must be >= 0", max_speed_change);
  require(max_heading_change >= 0 && max_heading_change <= std::numbers::pi, "max_heading_change",
          "must be in [0, pi] rad", max_heading_change);
  require(max_climb_rate > 0, "max_climb_rate", "must be > 0 m/step", max_climb_rate);
  require(max_climb_rate_change >= 0, "max_climb_rate_change", "must be >= 0", max_climb_rate_change);
  require(range_finder_count == kRangeFinderCount, "range_finder_count",
          "must be 12 (fixed by the observation layout)", range_finder_count);
  require(range_finder_max_range > 0, "range_finder_max_range", "must be > 0 m", range_finder_max_range);
  require(range_finder_beam_depth >= 0 && range_finder_beam_depth <= ceiling, "range_finder_beam_depth",
          "must be in [0, ceiling] m", range_finder_beam_depth);
  for (double a : range_finder_angles)
    require(std::isfinite(a), "range_finder_angles", "must be finite", a);
  require(arrival_radius > 0, "arrival_radius", "must be > 0 m", arrival_radius);
  require(stray_distance > arrival_radius, "stray_distance", "must exceed arrival_radius", stray_distance);
  require(max_steps >= 1, "max_steps", "must be >= 1", max_steps);
  require(target_distance_scale > 0, "target_distance_scale", "must be > 0 m", target_distance_scale);
  require(approach_exponent >= 0 && approach_exponent * max_speed * 2 < 700, "approach_exponent",
          "must be >= 0 and keep exp(approach_exponent * 2 max_speed) finite", approach_exponent);
  require(obstacle_penalty_scale >= 0, "obstacle_penalty_scale", "must be >= 0", obstacle_penalty_scale);
  for (auto [name, v] : {std::pair{"stray_penalty", stray_penalty}, {"step_reward", step_reward},
                         {"arrival_reward", arrival_reward}, {"collision_reward", collision_reward}})
    require(std::isfinite(v), name, "must be finite", v);
}

namespace {

// The settings that pick one of two words: one parser, one message shape.
template <class Mode>
Mode one_of_two(std::string_view key, std::string_view text, std::pair<const char*, Mode> first,
                std::pair<const char*, Mode> second) {
  if (text == first.first) return first.second;
  if (text == second.first) return second.second;
  throw std::runtime_error("env config: '" + std::string(key) + "' must be \"" + first.first + "\" or \"" +
                           second.first + "\", got \"" + std::string(text) + "\"");
}

}  // namespace

std::string_view to_string(RewardMode mode) { return mode == RewardMode::shaped ? "shaped" : "sparse"; }
RewardMode reward_mode_from_string(std::string_view text) {
  return one_of_two("reward_mode", text, std::pair{"shaped", RewardMode::shaped}, std::pair{"sparse", RewardMode::sparse});
}

std::string_view to_string(ApproachDistance mode) { return mode == ApproachDistance::three_d ? "3d" : "horizontal"; }
ApproachDistance approach_distance_from_string(std::string_view text) {
  return one_of_two("approach_distance", text, std::pair{"3d", ApproachDistance::three_d},
                    std::pair{"horizontal", ApproachDistance::horizontal});
}

std::string_view to_string(SpeedAction mode) { return mode == SpeedAction::change ? "change" : "target"; }
SpeedAction speed_action_from_string(std::string_view text) {
  return one_of_two("speed_action", text, std::pair{"change", SpeedAction::change},
                    std::pair{"target", SpeedAction::target});
}

}  // namespace sdnav::envs
