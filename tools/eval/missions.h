// The paper's evaluation protocol (§IV-B): `missions` navigation tasks in each of `scenes` random
// scenes, flown by a deterministic policy. A scene is one obstacle field drawn from the world's
// config; each mission of that scene draws a new start and goal in it (same rules as training:
// envs::sample_task). Outcomes give success / collision / stray rates with Wilson 95 % intervals;
// successful missions give the mean path length beside the mean straight-line start-goal distance.
//
// Every draw is seeded from (protocol seed, scene, mission) alone, so one mission's result does not
// depend on which missions ran before it, and two policies are evaluated on exactly the same tasks.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "envs/env_config.h"
#include "core/base/setting_range.h"
#include "envs/uav_env.h"
#include "nets/policies/policy.h"
#include "tools/results/stats.h"

namespace sdnav::tools {

// The ranges validate() checks the protocol's counts with (and `sdnav eval` its flags). The caps keep
// the mission ids scene * 1000003 + mission distinct and the total count within an int.
inline constexpr base::SettingRange kScenesRange = base::SettingRange::closed(1, 10000).whole_numbers();
inline constexpr base::SettingRange kMissionsRange = base::SettingRange::closed(1, 100000).whole_numbers();
inline constexpr base::SettingRange kTrajectoryLimitRange = base::SettingRange::at_least(1).whole_numbers();

struct EvalProtocol {
  int scenes = 10;             // random obstacle fields
  int missions = 100;          // start/goal tasks per scene
  std::uint64_t seed = 1000;   // evaluation seed (keep it apart from training seeds)
  std::string trajectories_dir;  // non-empty: DIR/scene_SS/mission_MMM/{scene.json,trajectory.csv}
  std::optional<int> trajectory_limit;  // write files for the first N missions only (absent: every mission)
  std::string scene_file;      // set by run_scene: the one saved task flown (scenes = missions = 1)
  void validate() const;       // throws naming a count out of its range
};

// One mission's folder under a trajectories_dir: DIR/scene_SS/mission_MMM.
std::string mission_dir(const std::string& trajectories_dir, int scene, int mission);

struct MissionRow {
  int scene = 0;
  int mission = 0;
  envs::Outcome outcome = envs::Outcome::none;
  envs::Contact contact = envs::Contact::none;  // what a collision hit
  int steps = 0;
  double path_length = 0;        // m, 3-D, as flown
  double straight_distance = 0;  // m, 3-D start-goal distance
  double final_distance = 0;     // m, to the goal when the mission ended
  double total_reward = 0;
};

struct EvalSummary {
  int missions = 0;
  Proportion success, collision, stray;  // Wilson 95 %
  // Collisions by what they hit: ground, obstacle, boundary (a mission has one contact at most).
  std::int64_t ground_contacts = 0, obstacle_contacts = 0, boundary_contacts = 0;
  // Successful missions only; NaN when none succeeded.
  double mean_path_length = std::numeric_limits<double>::quiet_NaN();
  std::optional<Interval> path_length_ci;  // percentile bootstrap of the mean (>= 2 successes)
  double mean_straight_distance_success = std::numeric_limits<double>::quiet_NaN();
  double mean_straight_distance = 0;     // over all missions
};

struct EvalResult {
  std::string series;       // palette key of the policy
  nlohmann::json policy;    // Policy::describe()
  std::string env_name;     // preset name or "" (informational)
  envs::EnvConfig env;      // the world as evaluated (overrides applied)
  EvalProtocol protocol;
  std::vector<MissionRow> rows;
  EvalSummary summary;
};

// Called after each mission with (missions done, missions total).
using MissionProgress = std::function<void(int, int)>;

EvalResult run_missions(nets::Policy& policy, const envs::EnvConfig& env, const EvalProtocol& protocol,
                        const MissionProgress& progress = {});

// One saved task (a scene.json, e.g. from --trajectories) flown once: its world size, range finders,
// start, goal and obstacle sets; the rest of the world from `env`. With protocol.trajectories_dir,
// DIR/scene.json + DIR/trajectory.csv. A bad scene file is refused naming the field.
EvalResult run_scene(nets::Policy& policy, const envs::EnvConfig& env, const std::string& scene_path,
                     const EvalProtocol& protocol);

// Summary of any set of rows (also used to re-summarise a JSON file's rows).
EvalSummary summarize_missions(const std::vector<MissionRow>& rows);

// result.json: {"series", "policy", "env_name", "env", "protocol", "summary", "missions": [rows]}.
nlohmann::json to_json(const EvalResult& result);
nlohmann::json to_json(const EvalSummary& summary);
// Throws naming a missing or malformed key.
EvalResult eval_result_from_json(const nlohmann::json& j);
void write_eval_json(const std::string& path, const EvalResult& result);  // atomic
EvalResult read_eval_json(const std::string& path);

}  // namespace sdnav::tools
