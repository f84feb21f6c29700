#include "envs/env_config.h"

#include <cmath>
#include <numbers>
#include <type_traits>
#include <stdexcept>
#include <utility>

#include "core/base/number_text.h"
#include "core/base/settings_reader.h"
#include "envs/scene_generator.h"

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
  f("target_reward", c.target_reward);
  f("approach_exponent", c.approach_exponent);
  f("target_reward_scale", c.target_reward_scale);
  f("approach_gain_limit", c.approach_gain_limit);
  f("stray_penalty", c.stray_penalty);
  f("obstacle_reward", c.obstacle_reward);
  f("obstacle_penalty_scale", c.obstacle_penalty_scale);
  f("walls_in_obstacle_reward", c.walls_in_obstacle_reward);
  f("shaping_gamma", c.shaping_gamma);
  f("step_reward", c.step_reward);
  f("ground_penalty_scale", c.ground_penalty_scale);
  f("ground_clearance", c.ground_clearance);
  f("overspeed_penalty_scale", c.overspeed_penalty_scale);
  f("arrival_reward", c.arrival_reward);
  f("collision_reward", c.collision_reward);
}

// The words of the settings that are one of a few, read and written only here.
constexpr std::array<std::pair<std::string_view, RewardMode>, 2> kRewardModeNames{
    {{"shaped", RewardMode::shaped}, {"sparse", RewardMode::sparse}}};
constexpr std::array<std::pair<std::string_view, ApproachDistance>, 2> kApproachDistanceNames{
    {{"3d", ApproachDistance::three_d}, {"horizontal", ApproachDistance::horizontal}}};
constexpr std::array<std::pair<std::string_view, TargetReward>, 3> kTargetRewardNames{
    {{"paper", TargetReward::paper}, {"linear", TargetReward::linear}, {"potential", TargetReward::potential}}};
constexpr std::array<std::pair<std::string_view, ObstacleReward>, 2> kObstacleRewardNames{
    {{"paper", ObstacleReward::paper}, {"potential", ObstacleReward::potential}}};
constexpr std::array<std::pair<std::string_view, ApproachGainLimit>, 2> kApproachGainLimitNames{
    {{"none", ApproachGainLimit::none}, {"stopping", ApproachGainLimit::stopping}}};

constexpr const auto& names_of(RewardMode) { return kRewardModeNames; }
constexpr const auto& names_of(ApproachDistance) { return kApproachDistanceNames; }
constexpr const auto& names_of(TargetReward) { return kTargetRewardNames; }
constexpr const auto& names_of(ObstacleReward) { return kObstacleRewardNames; }
constexpr const auto& names_of(ApproachGainLimit) { return kApproachGainLimitNames; }

template <class T>
constexpr bool is_mode = std::is_enum_v<T>;

template <class T>
void read_field(base::SettingsReader& r, const char* key, T& field) {
  if constexpr (is_mode<T>) r.read_choice(key, field, names_of(field));
  else r.read(key, field);
}

template <class T>
nlohmann::json write_field(const T& field) {
  if constexpr (is_mode<T>) return std::string(base::choice_name(names_of(field), field));
  else return field;
}

// `rule` as in base::require_setting: "> 0 m", "in [0, 1]".
void require(bool ok, std::string_view field, std::string_view rule, double value) {
  base::require_setting(ok, "env." + std::string(field), rule, base::short_text(value));
}

void require_in(const SettingRange& range, std::string_view field, double value) {
  if (!range.contains(value)) throw std::runtime_error(range.violation("config key env." + std::string(field), base::short_text(value)));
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
  visit_fields(*this, [&](const char* key, const auto& field) { j[key] = write_field(field); });
  return j;
}

EnvConfig EnvConfig::from_json(const nlohmann::json& j, EnvConfig defaults) {
  if (j.is_object() && j.contains("speed_action"))
    throw std::runtime_error("config key env.speed_action is now agent.speed_action: a target speed is the policy's "
                             "command, not the world's (docs/configuration.md)");
  base::SettingsReader r(j, "env");
  visit_fields(defaults, [&](const char* key, auto& field) { read_field(r, key, field); });
  r.finish();
  defaults.validate();
  return defaults;
}

EnvConfig EnvConfig::from_json(const nlohmann::json& j) { return from_json(j, EnvConfig{}); }

void EnvConfig::validate() const {
  require(area_side > 0, "area_side", "> 0 m", area_side);
  require_in(kAreaFactorRange, "area_factor", area_factor);
  require_in(kDensityRange, "density", density);
  require_in(kRefreshIntervalRange, "refresh_interval", refresh_interval);
  require(grid_period > 0 && grid_period <= world_side(), "grid_period", "in (0, world side]",
          grid_period);
  require(grid_cells(world_side(), world_side(), grid_period) <= kMaxGridCells, "grid_period",
          "coarse enough for at most " + base::short_text(kMaxGridCells) + " grid cells in a " + base::short_text(world_side()) + " m world", grid_period);
  require(cylinder_radius > 0, "cylinder_radius", "> 0 m", cylinder_radius);
  require(box_half_size > 0, "box_half_size", "> 0 m", box_half_size);
  const double footprint = std::max(cylinder_radius, box_half_size * (box_random_yaw ? std::sqrt(2.0) : 1.0));
  require(min_spacing <= grid_period, "min_spacing", "<= grid_period", min_spacing);
  require(2 * footprint < min_spacing, "min_spacing", "> two obstacle footprint radii", min_spacing);
  require(position_jitter >= 0 && position_jitter <= (grid_period - min_spacing) / 2 + 1e-9, "position_jitter",
          "in [0, (grid_period - min_spacing) / 2]", position_jitter);
  require(box_fraction >= 0 && box_fraction <= 1, "box_fraction", "in [0, 1]", box_fraction);
  require(height_base + height_step > 0, "height_step", "> -height_base (obstacles need a positive height)", height_step);
  require(height_step >= 0, "height_step", ">= 0 m", height_step);
  require(height_levels >= 1, "height_levels", ">= 1", height_levels);
  require(ceiling > 0, "ceiling", "> 0 m", ceiling);
  require(altitude_floor >= 0 && altitude_floor <= start_goal_altitude_min, "altitude_floor",
          "in [0, start_goal_altitude_min]", altitude_floor);
  require(start_goal_altitude_min > 0, "start_goal_altitude_min", "above the ground (> 0 m)",
          start_goal_altitude_min);
  require(start_goal_altitude_max >= start_goal_altitude_min, "start_goal_altitude_max",
          ">= start_goal_altitude_min", start_goal_altitude_max);
  require(start_goal_altitude_max <= ceiling, "start_goal_altitude_max", "<= ceiling",
          start_goal_altitude_max);
  require(min_start_goal_distance >= 0 && min_start_goal_distance < world_side() * 0.9,
          "min_start_goal_distance", "in [0, 0.9 * world side)", min_start_goal_distance);
  require(task_clearance >= 0, "task_clearance", ">= 0 m", task_clearance);
  require(refresh_clearance >= 0, "refresh_clearance", ">= 0 m", refresh_clearance);
  require(max_speed > 0, "max_speed", "> 0 m/step", max_speed);
  require(min_speed >= 0 && min_speed <= max_speed, "min_speed", "in [0, max_speed]", min_speed);
  require(initial_speed >= min_speed && initial_speed <= max_speed, "initial_speed",
          "in [min_speed, max_speed]", initial_speed);
  require(max_speed_change >= 0, "max_speed_change", ">= 0", max_speed_change);
  require(max_heading_change >= 0 && max_heading_change <= std::numbers::pi, "max_heading_change",
          "in [0, pi] rad", max_heading_change);
  require(max_climb_rate > 0, "max_climb_rate", "> 0 m/step", max_climb_rate);
  require(max_climb_rate_change >= 0, "max_climb_rate_change", ">= 0", max_climb_rate_change);
  require(range_finder_count == kRangeFinderCount, "range_finder_count",
          "12 (fixed by the observation layout)", range_finder_count);
  require(range_finder_max_range > 0, "range_finder_max_range", "> 0 m", range_finder_max_range);
  require(range_finder_beam_depth >= 0 && range_finder_beam_depth <= ceiling, "range_finder_beam_depth",
          "in [0, ceiling] m", range_finder_beam_depth);
  for (double a : range_finder_angles)
    require(std::isfinite(a), "range_finder_angles", "finite", a);
  require(arrival_radius > 0, "arrival_radius", "> 0 m", arrival_radius);
  require(stray_distance > arrival_radius, "stray_distance", "> arrival_radius", stray_distance);
  require(max_steps >= 1, "max_steps", ">= 1", max_steps);
  require(target_distance_scale > 0, "target_distance_scale", "> 0 m", target_distance_scale);
  require(approach_exponent >= 0 && approach_exponent * max_speed * 2 < 700, "approach_exponent",
          ">= 0 and keep exp(approach_exponent * 2 max_speed) finite", approach_exponent);
  require(obstacle_penalty_scale >= 0, "obstacle_penalty_scale", ">= 0", obstacle_penalty_scale);
  require(std::isfinite(target_reward_scale) && target_reward_scale >= 0, "target_reward_scale", ">= 0 per m",
          target_reward_scale);
  require(shaping_gamma > 0 && shaping_gamma <= 1, "shaping_gamma", "in (0, 1]", shaping_gamma);
  require(std::isfinite(ground_penalty_scale) && ground_penalty_scale >= 0, "ground_penalty_scale", ">= 0",
          ground_penalty_scale);
  require(ground_clearance > 0 && std::isfinite(ground_clearance), "ground_clearance", "> 0 m", ground_clearance);
  require(std::isfinite(overspeed_penalty_scale) && overspeed_penalty_scale >= 0, "overspeed_penalty_scale", ">= 0 per m/step",
          overspeed_penalty_scale);
  for (auto [name, v] : {std::pair{"stray_penalty", stray_penalty}, {"step_reward", step_reward},
                         {"arrival_reward", arrival_reward}, {"collision_reward", collision_reward}})
    require(std::isfinite(v), name, "finite", v);
  require(episode_obstacle_bound(*this) <= kMaxEpisodeObstacles, "refresh_interval", "0 or rare enough for at most " +
          base::short_text(kMaxEpisodeObstacles) + " obstacles in an episode of max_steps " + std::to_string(max_steps), refresh_interval);
}

}  // namespace sdnav::envs
