#include "envs/env_config.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "core/base/number_text.h"
#include "core/base/settings.h"
#include "envs/free_space.h"
#include "envs/layouts.h"
#include "envs/scene_generator.h"
#include "envs/spatial_grid.h"

namespace sdnav::envs {
namespace {

using base::SettingRange;

// The words of the settings that are one of a few.
constexpr base::NameTable<RewardMode, 2> kRewardModeNames{{{"shaped", RewardMode::shaped}, {"sparse", RewardMode::sparse}}};
constexpr base::NameTable<ApproachDistance, 2> kApproachDistanceNames{
    {{"3d", ApproachDistance::three_d}, {"horizontal", ApproachDistance::horizontal}}};
constexpr base::NameTable<TargetReward, 3> kTargetRewardNames{
    {{"paper", TargetReward::paper}, {"linear", TargetReward::linear}, {"potential", TargetReward::potential}}};
constexpr base::NameTable<ObstacleReward, 2> kObstacleRewardNames{
    {{"paper", ObstacleReward::paper}, {"potential", ObstacleReward::potential}}};
constexpr base::NameTable<ApproachGainLimit, 2> kApproachGainLimitNames{
    {{"none", ApproachGainLimit::none}, {"stopping", ApproachGainLimit::stopping}}};

// exp(x) overflows a double past x = 709.78; the approach reward's exponent stays below this.
constexpr double kLargestExpArgument = 700;

constexpr SettingRange kPositiveMetres = SettingRange::above(0).in_units("m");
constexpr SettingRange kMetresAtLeastZero = SettingRange::at_least(0).in_units("m");
constexpr SettingRange kPositiveSpeed = SettingRange::above(0).in_units("m/step");
constexpr SettingRange kFraction = SettingRange::closed(0, 1);
constexpr SettingRange kAtLeastZero = SettingRange::at_least(0);

// Every setting once, in the order of the file, with its range (core/base/settings.h), in four
// groups. The rules between settings follow in validate().

// The obstacle field and the task drawn in it.
const auto visit_world_settings = [](auto& c, auto& v) {
  v("area_side", c.area_side, kPositiveMetres);
  v("area_factor", c.area_factor, kAreaFactorRange);
  v("density", c.density, kDensityRange);
  v("refresh_interval", c.refresh_interval, kRefreshIntervalRange);
  v("grid_period", c.grid_period);
  v("min_spacing", c.min_spacing);
  v("position_jitter", c.position_jitter);
  v("cylinder_radius", c.cylinder_radius, kPositiveMetres);
  v("box_half_size", c.box_half_size, kPositiveMetres);
  v("box_fraction", c.box_fraction, kFraction);
  v("box_random_yaw", c.box_random_yaw);
  v("height_base", c.height_base);
  v("height_step", c.height_step, kMetresAtLeastZero);
  v("height_levels", c.height_levels, SettingRange::at_least(1));
  v("ceiling", c.ceiling, kPositiveMetres);
  v("altitude_floor", c.altitude_floor);
  v("start_goal_altitude_min", c.start_goal_altitude_min, kPositiveMetres.spelled("above the ground (> 0 m)"));
  v("start_goal_altitude_max", c.start_goal_altitude_max);
  v("min_start_goal_distance", c.min_start_goal_distance);
  v("task_clearance", c.task_clearance, kMetresAtLeastZero);
  v("refresh_clearance", c.refresh_clearance, kMetresAtLeastZero);
  v("layout", c.layout);
};

// The walls layout's structures (the "walls" section).
const auto visit_walls_settings = [](auto& w, auto& v) {
  v("structures_per_km2", w.structures_per_km2, SettingRange::closed(0, kMaxStructuresPerKm2));
  v("dead_end_weight", w.dead_end_weight, kAtLeastZero);
  v("courtyard_weight", w.courtyard_weight, kAtLeastZero);
  v("canyon_weight", w.canyon_weight, kAtLeastZero);
  v("long_walls", w.long_walls, SettingRange::closed(0, kMaxLongWalls));
  v("size_min", w.size_min, kPositiveMetres);
  v("size_max", w.size_max, kPositiveMetres);
  v("canyon_width", w.canyon_width, kPositiveMetres);
  v("gate_width", w.gate_width, kPositiveMetres);
  v("gap_reach", w.gap_reach, kPositiveMetres);
  v("thickness", w.thickness, kPositiveMetres);
  v("height", w.height, kPositiveMetres);
  v("street_width", w.street_width, kPositiveMetres);
  v("site_distance_min", w.site_distance_min, kMetresAtLeastZero);
  v("site_distance_max", w.site_distance_max, kMetresAtLeastZero);
  v("path_cell", w.path_cell, kPositiveMetres);
};

// The UAV's motion limits, its range finders and the episode's end.
const auto visit_flight_settings = [](auto& c, auto& v) {
  v("max_speed", c.max_speed, kPositiveSpeed);
  v("min_speed", c.min_speed);
  v("initial_speed", c.initial_speed);
  v("max_speed_change", c.max_speed_change, kAtLeastZero);
  v("max_heading_change", c.max_heading_change, SettingRange::closed(0, std::numbers::pi).spelled("in [0, pi] rad"));
  v("max_climb_rate", c.max_climb_rate, kPositiveSpeed);
  v("max_climb_rate_change", c.max_climb_rate_change, kAtLeastZero);
  v("range_finder_count", c.range_finder_count,
    SettingRange::exactly(kRangeFinderCount).noting("fixed by the observation layout"));
  v("range_finder_max_range", c.range_finder_max_range, kPositiveMetres);
  v("range_finder_angles", c.range_finder_angles, SettingRange::finite());
  v("sense_boundary", c.sense_boundary);
  v("range_finder_beam_depth", c.range_finder_beam_depth);
  v("arrival_radius", c.arrival_radius, kPositiveMetres);
  v("stray_distance", c.stray_distance);
  v("max_steps", c.max_steps, SettingRange::at_least(1));
  v("target_distance_scale", c.target_distance_scale, kPositiveMetres);
};

// The reward and its terms (envs/reward.h).
const auto visit_reward_settings = [](auto& c, auto& v) {
  v("reward_mode", c.reward_mode, kRewardModeNames);
  v("approach_distance", c.approach_distance, kApproachDistanceNames);
  v("target_reward", c.target_reward, kTargetRewardNames);
  v("approach_exponent", c.approach_exponent);
  v("target_reward_scale", c.target_reward_scale, kAtLeastZero.in_units("per m"));
  v("approach_gain_limit", c.approach_gain_limit, kApproachGainLimitNames);
  v("stray_penalty", c.stray_penalty, SettingRange::finite());
  v("obstacle_reward", c.obstacle_reward, kObstacleRewardNames);
  v("obstacle_penalty_scale", c.obstacle_penalty_scale, kAtLeastZero);
  v("walls_in_obstacle_reward", c.walls_in_obstacle_reward);
  v("shaping_gamma", c.shaping_gamma, SettingRange::left_open(0, 1));
  v("step_reward", c.step_reward, SettingRange::finite());
  v("ground_penalty_scale", c.ground_penalty_scale, kAtLeastZero);
  v("ground_clearance", c.ground_clearance, kPositiveMetres);
  v("overspeed_penalty_scale", c.overspeed_penalty_scale, kAtLeastZero.in_units("per m/step"));
  v("arrival_reward", c.arrival_reward, SettingRange::finite());
  v("collision_reward", c.collision_reward, SettingRange::finite());
};

const auto visit_settings = [](auto& c, auto& v) {
  visit_world_settings(c, v);
  v.section("walls", [&](auto& w) { visit_walls_settings(c.walls, w); });
  visit_flight_settings(c, v);
  visit_reward_settings(c, v);
};

// A rule between settings, in the words of the range errors: "config key env.<key> must be <rule>, got <value>".
void require(bool ok, std::string_view key, std::string_view rule, double value) {
  base::require_setting(ok, "env." + std::string(key), rule, base::setting_value_text(value));
}

}  // namespace

double EnvConfig::world_side() const { return area_side * std::sqrt(area_factor); }

namespace {

// Each preset: its name and what it changes of the paper's defaults (EnvConfig{}), in
// kEnvPresets' order (checked below). A preset is one row here and its name there.
struct Preset {
  std::string_view name;
  void (*apply)(EnvConfig& c);
};
constexpr std::array<Preset, kEnvPresets.size()> kPresets{{
    {"ENV-I", [](EnvConfig& c) { c.density = 0.4; }},
    {"ENV-II", [](EnvConfig& c) { c.density = 0.8; }},
    {"ENV-III", [](EnvConfig& c) {
       c.density = 0.6;
       c.area_factor = 8.0;
     }},
    {"ENV-IV", [](EnvConfig& c) {
       c.density = 0.4;
       c.refresh_interval = 45;
     }},
    {"WALLS-SPARSE", [](EnvConfig& c) {
       c.layout = "walls";
       c.density = 0.1;
     }},
    {"WALLS-DENSE", [](EnvConfig& c) {
       c.layout = "walls";
       c.density = 0.2;
       c.walls.structures_per_km2 = 2.5;
       c.walls.long_walls = 2;
     }},
    // WALLS-SPARSE's walls around ENV-IV's moving obstacles
    {"WALLS-DYNAMIC", [](EnvConfig& c) {
       c.layout = "walls";
       c.density = 0.4;
       c.refresh_interval = 45;
     }},
}};
constexpr bool presets_in_order() {
  for (std::size_t i = 0; i < kPresets.size(); ++i)
    if (kPresets[i].name != kEnvPresets[i]) return false;
  return true;
}
static_assert(presets_in_order(), "one row of kPresets per name of kEnvPresets, in its order");

}  // namespace

EnvConfig EnvConfig::preset(std::string_view name) {
  for (const Preset& p : kPresets) {
    if (p.name != name) continue;
    EnvConfig c;
    p.apply(c);
    return c;
  }
  std::string known;
  for (std::string_view p : kEnvPresets) known += (known.empty() ? "" : ", ") + std::string(p);
  throw std::runtime_error("unknown environment preset '" + std::string(name) + "' (known: " + known + ")");
}

nlohmann::json EnvConfig::to_json() const { return base::settings_to_json(*this, visit_settings); }

EnvConfig EnvConfig::from_json(const nlohmann::json& j, EnvConfig defaults) {
  if (j.is_object() && j.contains("speed_action"))
    throw std::runtime_error("config key env.speed_action is now agent.speed_action: a target speed is the policy's "
                             "command, not the world's (docs/configuration.md)");
  base::load_settings(j, "env", defaults, visit_settings);
  defaults.validate();
  return defaults;
}

EnvConfig EnvConfig::from_json(const nlohmann::json& j) { return from_json(j, EnvConfig{}); }

void EnvConfig::validate() const {
  base::check_setting_ranges("env", *this, visit_settings);
  // The rules between settings.
  require(grid_period > 0 && grid_period <= world_side(), "grid_period", "in (0, world side]", grid_period);
  require(grid_cells(world_side(), world_side(), grid_period) <= kMaxGridCells, "grid_period",
          "coarse enough for at most " + base::short_text(kMaxGridCells) + " grid cells in a " +
              base::short_text(world_side()) + " m world",
          grid_period);
  const double footprint = std::max(cylinder_radius, box_half_size * (box_random_yaw ? std::sqrt(2.0) : 1.0));
  require(min_spacing <= grid_period, "min_spacing", "<= grid_period", min_spacing);
  require(2 * footprint < min_spacing, "min_spacing", "> two obstacle footprint radii", min_spacing);
  require(position_jitter >= 0 && position_jitter <= (grid_period - min_spacing) / 2 + 1e-9, "position_jitter",
          "in [0, (grid_period - min_spacing) / 2]", position_jitter);
  require(height_base + height_step > 0, "height_step", "> -height_base (obstacles need a positive height)", height_step);
  require(altitude_floor >= 0 && altitude_floor <= start_goal_altitude_min, "altitude_floor",
          "in [0, start_goal_altitude_min]", altitude_floor);
  require(start_goal_altitude_max >= start_goal_altitude_min, "start_goal_altitude_max",
          ">= start_goal_altitude_min", start_goal_altitude_max);
  require(start_goal_altitude_max <= ceiling, "start_goal_altitude_max", "<= ceiling", start_goal_altitude_max);
  require(min_start_goal_distance >= 0 && min_start_goal_distance < world_side() * 0.9, "min_start_goal_distance",
          "in [0, 0.9 * world side)", min_start_goal_distance);
  require(min_speed >= 0 && min_speed <= max_speed, "min_speed", "in [0, max_speed]", min_speed);
  require(initial_speed >= min_speed && initial_speed <= max_speed, "initial_speed", "in [min_speed, max_speed]",
          initial_speed);
  require(range_finder_beam_depth >= 0 && range_finder_beam_depth <= ceiling, "range_finder_beam_depth",
          "in [0, ceiling] m", range_finder_beam_depth);
  require(stray_distance > arrival_radius, "stray_distance", "> arrival_radius", stray_distance);
  require(approach_exponent >= 0 && approach_exponent * max_speed * 2 < kLargestExpArgument, "approach_exponent",
          ">= 0 and keep exp(approach_exponent * 2 max_speed) finite", approach_exponent);
  const LayoutKind* kind = find_layout(layout);
  base::require_setting(kind != nullptr, "env.layout", "one of " + layout_choices(), "'" + layout + "'");
  if (kind->validate) kind->validate(*this);
  require(episode_obstacle_bound(*this) <= kMaxEpisodeObstacles, "refresh_interval",
          "0 or rare enough for at most " + base::short_text(kMaxEpisodeObstacles) +
              " obstacles in an episode of max_steps " + std::to_string(max_steps),
          refresh_interval);
}

}  // namespace sdnav::envs
