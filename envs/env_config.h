// Every constant of the world as a named setting, with the paper's value as the default where the
// paper gives one (docs/paper-notes.md, sections "World" and "Observation and reward", give the
// reason for each default the paper does not fix). JSON keys are the field names.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "envs/observation.h"
#include "core/base/setting_range.h"

namespace sdnav::envs {

enum class RewardMode { shaped, sparse };
// What d_t in r_tag (eq. 11) measures: the 3-D distance to the goal (the paper's reading) or its
// horizontal part, which does not pay for descending before the goal is near (docs/paper-notes.md).
enum class ApproachDistance { three_d, horizontal };
// The form of r_tag (eq. 11): the paper's exponential, linear in the gain, or potential-based
// (envs/reward.h gives each formula).
enum class TargetReward { paper, linear, potential };
// The form of r_obs (eq. 12): the paper's, or potential-based.
enum class ObstacleReward { paper, potential };
// Whether r_tag pays for approach speed the range finders cannot justify: "none" (the paper), or
// "stopping": the gain counts at most the speed from which the UAV could stop within its nearest
// reading (envs::stopping_speed).
enum class ApproachGainLimit { none, stopping };

// Evenly around the UAV, the first straight ahead, counter-clockwise, 30 degrees apart (radians,
// relative to the heading).
constexpr std::array<double, kRangeFinderCount> default_range_finder_angles() {
  std::array<double, kRangeFinderCount> angles{};
  for (int i = 0; i < kRangeFinderCount; ++i) angles[i] = 2.0 * 3.14159265358979323846 * i / kRangeFinderCount;
  return angles;
}

// The worlds of §IV-D, in the paper's order: the ones Table III and Fig. 8 iterate.
inline constexpr std::array<std::string_view, 4> kPaperEnvPresets{"ENV-I", "ENV-II", "ENV-III", "ENV-IV"};
// Worlds built of walls, beyond the paper (docs/paper-notes.md, "Worlds of walls"): sparse, dense,
// and dynamic (the sparse one's walls around ENV-IV's moving obstacles).
inline constexpr std::array<std::string_view, 3> kWallEnvPresets{"WALLS-SPARSE", "WALLS-DENSE", "WALLS-DYNAMIC"};
// Every preset EnvConfig::preset knows: the paper's, then the walls'.
inline constexpr std::array<std::string_view, kPaperEnvPresets.size() + kWallEnvPresets.size()> kEnvPresets = [] {
  std::array<std::string_view, kPaperEnvPresets.size() + kWallEnvPresets.size()> all{};
  for (std::size_t i = 0; i < kPaperEnvPresets.size(); ++i) all[i] = kPaperEnvPresets[i];
  for (std::size_t i = 0; i < kWallEnvPresets.size(); ++i) all[kPaperEnvPresets.size() + i] = kWallEnvPresets[i];
  return all;
}();

// Bounds of the walls layout's counts: far more than fit (a structure with its streets covers about
// 0.1 km^2), few enough that the world's work and memory stay bounded (envs/wall_layout.h).
inline constexpr double kMaxStructuresPerKm2 = 20;
inline constexpr int kMaxLongWalls = 10;

// The structures of the walls layout (envs/wall_layout.h draws them; docs/configuration.md, "env.walls").
struct WallSettings {
  double structures_per_km2 = 1.25;  // dead ends, courtyards and canyons per km^2 (fewer when they do not fit)
  double dead_end_weight = 1.0;      // how often each kind is drawn, relative to the others
  double courtyard_weight = 1.0;
  double canyon_weight = 1.0;
  int long_walls = 1;                // walls across the whole world, each with one gap
  double size_min = 200.0;           // m: a structure's size s, uniform in [size_min, size_max]: the
  double size_max = 300.0;           //   inner width and depth of a dead end, the inner side of a
                                     //   courtyard, the length of a canyon
  double canyon_width = 80.0;        // m, inner width of a canyon
  double gate_width = 80.0;          // m, a courtyard's gate and a long wall's gap
  double gap_reach = 300.0;          // m: a long wall's gap is centred at most this far from one end
  double thickness = 20.0;           // m
  double height = 200.0;             // m, above the ceiling: climbing over is no way out
  double street_width = 80.0;        // m kept free between structures, long walls, the boundary and
                                     //   the grid's obstacles
  double site_distance_min = 60.0;   // m: a task's end outside a structure lies this far beyond it,
  double site_distance_max = 250.0;  //   uniformly in [min, max]
  double path_cell = 10.0;           // m, raster of the check that a path leads from start to goal
};

struct EnvConfig {
  // --- world (§IV-A) ---
  double area_side = 1800.0;        // m, side of the square training area (x_a = 1)
  double area_factor = 1.0;         // x_a: multiplies the AREA, so side = area_side * sqrt(x_a)
  double density = 0.4;             // x_d: fraction of grid cells (period grid_period) holding an obstacle
  int refresh_interval = 0;         // x_f: obstacles re-sampled every x_f steps; 0 = static
  double grid_period = 180.0;       // m, side of the obstacle grid's cells (at least; see scene_generator.h)
  double min_spacing = 180.0;       // m, minimum distance between obstacle centres (<= grid_period)
  double position_jitter = 0.0;     // m, uniform offset of an obstacle from its cell centre per axis;
                                    //   at most (grid_period - min_spacing) / 2, which keeps the spacing
  double cylinder_radius = 60.0;    // m
  double box_half_size = 60.0;      // m, half the side of a cube's footprint
  double box_fraction = 0.5;        // probability that an obstacle is a box rather than a cylinder
  bool box_random_yaw = false;      // boxes axis-aligned unless set
  double height_base = 30.0;        // m: heights are height_base + height_step * k, k uniform in
  double height_step = 23.0;        //    1..height_levels (gym-uav: 53..237 m, the paper's 30-240 m)
  int height_levels = 9;
  double ceiling = 150.0;           // m, highest allowed altitude (below the tallest obstacles)
  double altitude_floor = 0.0;      // m, lowest altitude the autopilot holds, like the ceiling;
                                    //   0 = none: the ground is a collision
  double start_goal_altitude_min = 30.0;   // m, altitude band of start and goal
  double start_goal_altitude_max = 120.0;
  double min_start_goal_distance = 200.0;  // m, horizontal
  double task_clearance = 20.0;     // m, start/goal to obstacle surfaces and to the world boundary
  double refresh_clearance = 10.0;  // m, a refreshed obstacle's surface to the UAV and to the goal: the
                                    //   paper redraws anywhere but on them (10 m = the arrival radius)
  std::string layout = "grid";      // a registered layout (envs/layouts.h): grid, the paper's; walls, wall
                                    //   structures first, the grid's obstacles between them, and every
                                    //   task drawn around a structure (beyond the paper)
  WallSettings walls;               // the walls layout's structures (unused by the grid layout)
  // --- UAV kinematics, eq. (1); per-step maxima scale the actions ---
  double max_speed = 50.0;          // m/step
  double min_speed = 0.0;           // m/step (a multicopter may hover)
  double initial_speed = 0.0;       // m/step
  double max_speed_change = 5.0;    // m/step per step
  double max_heading_change = 0.7853981633974483;  // rad per step (45 deg)
  double max_climb_rate = 10.0;     // m/step
  double max_climb_rate_change = 2.0;  // m/step per step
  // --- range finders ---
  int range_finder_count = kRangeFinderCount;  // fixed by the observation layout
  double range_finder_max_range = 100.0;       // m, D_r
  std::array<double, kRangeFinderCount> range_finder_angles = default_range_finder_angles();  // rad
  bool sense_boundary = true;       // the world's boundary is a wall the range finders see
  // m: the rays also see an obstacle whose top lies at most this far below the UAV, at the slant
  //   distance to its top edge (a beam with a vertical spread, or a downward view: the paper's
  //   future work). 0 = the paper's horizontal rays, blind to everything lower than the UAV.
  double range_finder_beam_depth = 0.0;
  // --- target and termination ---
  double arrival_radius = 10.0;     // m, 3-D distance from the goal that counts as arrival
  double stray_distance = 10000.0;  // m, d_0: farther than this from the goal ends the episode (stray)
  int max_steps = 300;              // steps; reaching it truncates the episode (outcome stray)
  double target_distance_scale = 1800.0;  // m, divides the horizontal goal distance in s_g
  // --- reward, eq. (11-13) and Table II, plus terms the paper lacks (envs/reward.h) ---
  // A reward setting changes what training pays, never what an observation means: a model is
  // never refused in a world for its reward settings (nets::observation_scale_mismatch).
  RewardMode reward_mode = RewardMode::shaped;  // sparse: only the terminal terms
  ApproachDistance approach_distance = ApproachDistance::three_d;  // d_t in r_tag
  TargetReward target_reward = TargetReward::paper;  // r_tag's form
  double approach_exponent = 0.05;  // paper form: r_tag = sign(Δd) exp(approach_exponent |Δd|)
  double target_reward_scale = 0.2; // 1/m, k of the linear (k Δd) and potential (Φ = -k d_t) forms
  ApproachGainLimit approach_gain_limit = ApproachGainLimit::none;  // cap on r_tag's Δd
  double stray_penalty = -30.0;     // r_tag when d_t > d_0
  ObstacleReward obstacle_reward = ObstacleReward::paper;  // r_obs's form
  double obstacle_penalty_scale = 50.0;  // σ in r_obs = σ (min_i d_i / D_r - 1)
  bool walls_in_obstacle_reward = true;  // r_obs's min_i d_i includes the boundary wall readings
  double shaping_gamma = 0.99;      // γ of the potential forms, γ Φ(s') - Φ(s): the agent's gamma
  double step_reward = -5.0;        // r_step
  double ground_penalty_scale = 0.0;  // c of the ground term -c max(0, 1 - z / ground_clearance); 0 = off
  double ground_clearance = 20.0;   // m, the altitude below which the ground term charges
  // per m/step of the overspeed term -c max(0, v - stopping_speed(nearest reading before the move)); 0 = off
  double overspeed_penalty_scale = 0.0;
  double arrival_reward = 500.0;    // terminal term on arrival (docs/paper-notes.md: why 500)
  double collision_reward = -500.0; // terminal term on collision

  double world_side() const;        // area_side * sqrt(area_factor)

  // A name of kEnvPresets: "ENV-I".."ENV-IV" (§IV-D) or a walls preset; an unknown name throws
  // naming it and the known ones.
  static EnvConfig preset(std::string_view name);
  nlohmann::json to_json() const;
  // Fields of j override `defaults`; an unknown key or a value of the wrong type throws naming it.
  // The result is validated.
  // (Two overloads rather than a default argument `base = {}`, which GCC 12 rejects inside the class.)
  static EnvConfig from_json(const nlohmann::json& j, EnvConfig defaults);
  static EnvConfig from_json(const nlohmann::json& j);
  // Throws naming the field and value of an impossible setting.
  void validate() const;
  // The scales that give the observation's entries their meaning in this world, and the goal
  // distance's bound (envs/observation.h: the episode ends past stray_distance).
  ObservationScales observation_scales() const {
    return {max_speed, max_climb_rate, ceiling, range_finder_max_range, target_distance_scale,
            stray_distance + max_speed};
  }
};

// The ranges of the settings a flag also sets: `sdnav eval` checks --density, --area-factor,
// --refresh-interval and its sweep points with them. Every other range is written where
// env_config.cpp lists the settings.
inline constexpr base::SettingRange kDensityRange = base::SettingRange::closed(0, 1);
// At most 100: the side is then 18 km (10,000 obstacle grid cells, 12.5 times ENV-III's area); the
// scene generator's work grows with the area, and a huge factor would never finish a scene.
inline constexpr base::SettingRange kAreaFactorRange = base::SettingRange::left_open(0, 100);
inline constexpr base::SettingRange kRefreshIntervalRange =
    base::SettingRange::at_least(0).whole_numbers().noting("0 = static");

}  // namespace sdnav::envs
