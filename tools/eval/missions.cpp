// Missions x scenes with a deterministic policy, and result.json.
#include "tools/eval/missions.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "core/base/files.h"
#include "core/base/json_file.h"
#include "core/base/random_streams.h"
#include "core/base/rng.h"
#include "envs/scene_generator.h"
#include "envs/scene_io.h"
#include "envs/spatial_grid.h"
#include "envs/trajectory.h"

namespace sdnav::tools {

std::string mission_dir(const std::string& trajectories_dir, int scene, int mission) {
  char name[64];
  std::snprintf(name, sizeof name, "scene_%02d/mission_%03d", scene, mission);
  return (std::filesystem::path(trajectories_dir) / name).string();
}

namespace {

// A new start and goal in `field` (a static scene: one obstacle set), indexed by `grid`.
envs::Scene with_new_task(const envs::Field& field, const envs::SpatialGrid& grid, const envs::EnvConfig& env,
                          base::Rng& rng) {
  envs::Scene s = envs::empty_scene(env);
  s.obstacle_sets.push_back({0, field.obstacles});
  const envs::Task task = envs::sample_task(env, field, grid, rng);
  s.start = task.start;
  s.goal = task.goal;
  s.start_heading = task.start_heading;
  return s;
}

MissionRow fly(nets::Policy& policy, envs::UavEnv& world, const envs::Scene& task, envs::EpisodeRecorder& recorder) {
  policy.reset();
  envs::ResetResult start = world.reset(task);
  recorder.start(start);
  envs::Observation observation = start.observation;
  MissionRow row;
  row.straight_distance = envs::norm(task.goal - task.start);
  for (;;) {
    envs::StepResult r = world.step(policy.act(observation));
    recorder.record(r);
    observation = r.observation;
    if (r.terminated || r.truncated) {
      row.outcome = r.info.outcome;
      row.contact = r.info.contact;
      row.steps = r.info.step;
      row.final_distance = r.info.distance_to_goal;
      break;
    }
  }
  row.path_length = recorder.path_length();
  row.total_reward = recorder.total_reward();
  return row;
}

envs::Outcome required_outcome(const std::string& text) {
  const envs::Outcome o = envs::outcome_from_string(text);
  if (o == envs::Outcome::none) throw std::runtime_error("mission outcome must be success|collision|stray, not none");
  return o;
}

}  // namespace

void EvalProtocol::validate() const {
  const auto require = [](const base::SettingRange& range, const char* name, int value) {
    if (!range.contains(value)) throw std::runtime_error(range.violation(name, std::to_string(value)));
  };
  require(kScenesRange, "eval scenes", scenes);
  require(kMissionsRange, "eval missions per scene", missions);
  if (trajectory_limit) require(kTrajectoryLimitRange, "eval trajectory limit", *trajectory_limit);
}

EvalResult run_missions(nets::Policy& policy, const envs::EnvConfig& env, const EvalProtocol& protocol,
                        const MissionProgress& progress) {
  protocol.validate();
  env.validate();
  EvalResult result;
  result.series = policy.series();
  result.policy = policy.describe();
  result.env = env;
  result.protocol = protocol;
  envs::UavEnv world(env, protocol.seed);
  envs::EpisodeRecorder recorder;
  const int total = protocol.scenes * protocol.missions;
  for (int s = 0; s < protocol.scenes; ++s) {
    base::Rng scene_rng(base::item_seed(protocol.seed, base::kSceneStream, s));
    const envs::Field field = envs::generate_field(env, scene_rng);
    envs::SpatialGrid grid;
    grid.build(field.obstacles, env.world_side(), env.world_side(), env.grid_period);
    for (int m = 0; m < protocol.missions; ++m) {
      const std::uint64_t id = static_cast<std::uint64_t>(s) * 1000003ULL + m;
      base::Rng task_rng(base::item_seed(protocol.seed, base::kTaskStream, id));
      const envs::Scene task = with_new_task(field, grid, env, task_rng);
      // A dynamic scene's refreshes come from the env's RNG: seed it per mission too.
      world.set_rng_state(base::Rng(base::item_seed(protocol.seed, base::kRefreshStream, id)).state());
      MissionRow row = fly(policy, world, task, recorder);
      row.scene = s;
      row.mission = m;
      const bool keep = !protocol.trajectory_limit || static_cast<int>(result.rows.size()) < *protocol.trajectory_limit;
      if (!protocol.trajectories_dir.empty() && keep) {
        const std::string dir = mission_dir(protocol.trajectories_dir, s, m);
        std::filesystem::create_directories(dir);
        envs::write_scene_json(dir + "/scene.json", world.scene());
        envs::write_trajectory_csv(dir + "/trajectory.csv", recorder.rows());
      }
      result.rows.push_back(row);
      if (progress) progress(static_cast<int>(result.rows.size()), total);
    }
  }
  result.summary = summarize_missions(result.rows);
  return result;
}

EvalResult run_scene(nets::Policy& policy, const envs::EnvConfig& env, const std::string& scene_path,
                     const EvalProtocol& protocol) {
  env.validate();
  const envs::Scene task = envs::read_scene_json(scene_path);  // refused, naming the field, before any flight
  EvalResult result;
  result.series = policy.series();
  result.policy = policy.describe();
  result.protocol = protocol;
  result.protocol.scenes = result.protocol.missions = 1;
  result.protocol.scene_file = scene_path;
  // Refreshes beyond the file's saved sets (a dynamic world flown longer than when it was saved)
  // are drawn from the evaluation seed.
  envs::UavEnv world(env, protocol.seed);
  envs::EpisodeRecorder recorder;
  result.rows.push_back(fly(policy, world, task, recorder));
  result.env = world.config();  // the scene's world size, ceiling and range finders, as flown
  if (!protocol.trajectories_dir.empty()) {
    std::filesystem::create_directories(protocol.trajectories_dir);
    envs::write_scene_json(protocol.trajectories_dir + "/scene.json", world.scene());
    envs::write_trajectory_csv(protocol.trajectories_dir + "/trajectory.csv", recorder.rows());
  }
  result.summary = summarize_missions(result.rows);
  return result;
}

EvalSummary summarize_missions(const std::vector<MissionRow>& rows) {
  if (rows.empty()) throw std::runtime_error("cannot summarise an evaluation with 0 missions");
  EvalSummary out;
  out.missions = static_cast<int>(rows.size());
  std::int64_t success = 0, collision = 0, stray = 0;
  std::vector<double> paths, success_straight, straight;
  for (const MissionRow& r : rows) {
    straight.push_back(r.straight_distance);
    switch (r.outcome) {
      case envs::Outcome::success:
        ++success;
        paths.push_back(r.path_length);
        success_straight.push_back(r.straight_distance);
        break;
      case envs::Outcome::collision:
        ++collision;
        if (r.contact == envs::Contact::ground) ++out.ground_contacts;
        if (r.contact == envs::Contact::obstacle) ++out.obstacle_contacts;
        if (r.contact == envs::Contact::boundary) ++out.boundary_contacts;
        break;
      default: ++stray; break;
    }
  }
  const auto n = static_cast<std::int64_t>(rows.size());
  out.success = proportion(success, n);
  out.collision = proportion(collision, n);
  out.stray = proportion(stray, n);
  out.mean_straight_distance = mean(straight);
  if (!paths.empty()) {
    out.mean_path_length = mean(paths);
    out.mean_straight_distance_success = mean(success_straight);
    if (paths.size() >= 2) out.path_length_ci = bootstrap_interval(paths, [](std::span<const double> x) { return mean(x); });
  }
  return out;
}

// ---- JSON ----

namespace {

nlohmann::json proportion_json(const Proportion& p) {
  return {{"count", p.successes}, {"missions", p.trials}, {"rate", p.rate}, {"ci95", {p.ci.lo, p.ci.hi}}};
}

// JSON has no NaN: a missing value is null.
nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

// A mission row's keys in result.json, named once: the writer and the reader go through them.
struct MissionKey {
  const char* key;
  std::function<nlohmann::json(const MissionRow&)> write;
  std::function<void(const nlohmann::json&, MissionRow&)> read;  // nlohmann's type errors name the key's value
};

template <class Field>
MissionKey member_key(const char* key, Field MissionRow::*field) {
  return {key, [field](const MissionRow& r) { return nlohmann::json(r.*field); },
          [field](const nlohmann::json& j, MissionRow& r) { r.*field = j.get<Field>(); }};
}

const std::vector<MissionKey>& mission_keys() {
  static const std::vector<MissionKey> keys = {
      member_key("scene", &MissionRow::scene),
      member_key("mission", &MissionRow::mission),
      {"outcome", [](const MissionRow& r) { return nlohmann::json(envs::to_string(r.outcome)); },
       [](const nlohmann::json& j, MissionRow& r) { r.outcome = required_outcome(j.get<std::string>()); }},
      {"contact", [](const MissionRow& r) { return nlohmann::json(envs::to_string(r.contact)); },
       [](const nlohmann::json& j, MissionRow& r) { r.contact = envs::contact_from_string(j.get<std::string>()); }},
      member_key("steps", &MissionRow::steps),
      member_key("path_length", &MissionRow::path_length),
      member_key("straight_distance", &MissionRow::straight_distance),
      member_key("final_distance", &MissionRow::final_distance),
      member_key("total_reward", &MissionRow::total_reward)};
  return keys;
}

nlohmann::json row_json(const MissionRow& r) {
  nlohmann::json j = nlohmann::json::object();
  for (const MissionKey& k : mission_keys()) j[k.key] = k.write(r);
  return j;
}

MissionRow row_from_json(const nlohmann::json& j) {
  MissionRow r;
  for (const MissionKey& k : mission_keys()) k.read(j.at(k.key), r);
  if (r.contact != envs::Contact::none && r.outcome != envs::Outcome::collision)
    throw std::runtime_error("mission contact '" + std::string(envs::to_string(r.contact)) + "' does not fit outcome '" +
                             std::string(envs::to_string(r.outcome)) + "'");
  return r;
}

// The results of early builds lacked env_name or a mission's contact, or held env.speed_action
// (before the target speed became the policy's). They are refused in one line rather than read
// with guessed values: `sdnav eval` (or `sdnav reproduce`) writes them again.
void refuse_early_result(const nlohmann::json& j) {
  const auto early = [](const std::string& what) {
    throw std::runtime_error("a result of an early sdnav build (" + what + "); evaluate again to read it");
  };
  if (!j.contains("env_name")) early("no 'env_name'");
  if (j.at("env").contains("speed_action")) early("its env holds 'speed_action'");
  const nlohmann::json& missions = j.at("missions");
  for (size_t i = 0; i < missions.size(); ++i)
    if (!missions[i].contains("contact")) early("no 'contact' in missions[" + std::to_string(i) + "]");
}

nlohmann::json protocol_json(const EvalProtocol& p) {
  nlohmann::json j = {{"scenes", p.scenes}, {"missions_per_scene", p.missions}, {"seed", p.seed}};
  if (!p.scene_file.empty()) j["scene_file"] = p.scene_file;
  return j;
}

}  // namespace

nlohmann::json to_json(const EvalSummary& s) {
  nlohmann::json j = {{"missions", s.missions},
                      {"success", proportion_json(s.success)},
                      {"collision", proportion_json(s.collision)},
                      {"stray", proportion_json(s.stray)},
                      {"collision_contacts",
                       {{"ground", s.ground_contacts}, {"obstacle", s.obstacle_contacts}, {"boundary", s.boundary_contacts}}},
                      {"mean_path_length", number_or_null(s.mean_path_length)},
                      {"path_length_ci95", nullptr},
                      {"mean_straight_distance_success", number_or_null(s.mean_straight_distance_success)},
                      {"mean_straight_distance", s.mean_straight_distance}};
  if (s.path_length_ci) j["path_length_ci95"] = {s.path_length_ci->lo, s.path_length_ci->hi};
  return j;
}

nlohmann::json to_json(const EvalResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const MissionRow& row : r.rows) rows.push_back(row_json(row));
  return {{"series", r.series},
          {"policy", r.policy},
          {"env_name", r.env_name},
          {"env", r.env.to_json()},
          {"protocol", protocol_json(r.protocol)},
          {"summary", to_json(r.summary)},
          {"missions", rows}};
}

EvalResult eval_result_from_json(const nlohmann::json& j) {
  try {
    EvalResult r;
    r.series = j.at("series").get<std::string>();
    r.policy = j.at("policy");
    refuse_early_result(j);
    r.env_name = j.at("env_name").get<std::string>();
    r.env = envs::EnvConfig::from_json(j.at("env"));
    const auto& p = j.at("protocol");
    r.protocol.scenes = p.at("scenes").get<int>();
    r.protocol.missions = p.at("missions_per_scene").get<int>();
    r.protocol.seed = p.at("seed").get<std::uint64_t>();
    r.protocol.scene_file = p.value("scene_file", std::string());
    for (const auto& row : j.at("missions")) r.rows.push_back(row_from_json(row));
    // The summary is recomputed from the rows, so the file's numbers and its rows cannot disagree.
    r.summary = summarize_missions(r.rows);
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("eval result JSON: ") + e.what());
  }
}

void write_eval_json(const std::string& path, const EvalResult& result) {
  base::write_file_atomic(path, to_json(result).dump(1) + "\n");
}

EvalResult read_eval_json(const std::string& path) {
  // Our own output, as large as the protocol made it (a result row per mission): no size limit.
  return base::read_json_file_as(path, eval_result_from_json, {.max_bytes = SIZE_MAX, .max_values = SIZE_MAX});
}

}  // namespace sdnav::tools
