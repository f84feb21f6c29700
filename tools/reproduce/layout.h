// The folder layout that `sdnav reproduce` writes and `sdnav figures --runs` reads:
//   runs/<algo>/seed_<k>/            a training run (episodes.csv, model.safetensors, ...)
//   eval/<ENV>/<name>.json           sdnav eval result; name = <algo>_seed<k> or a baseline (straight, apf, wallfollow);
//                                    ENV one of the paper's worlds or (paper budget) a walls world
//   trajectories/<ENV>/<name>/scene_SS/mission_MMM/{scene.json,trajectory.csv}
//   trajectories/dynamic/<name>/...  Fig. 11's flights: seed-0 models in ENV-I with x_f = 20
//   eval/dynamic/<name>.json          their eval result (the numbers are Table IV's business)
//   sweeps/<kind>/<name>.json|.csv   sdnav eval --sweep for one policy
//   best/eval/<ENV>/<name>.json      (budgets that validate) each run's best-kept model, best.safetensors,
//                                    in ENV-I..IV: the same layout under best/, so its Table III is drawn as the
//                                    final models' is, and its results never join the final models' series
// Learned algorithms pool the missions of all their seeds in one MetricPoint (the seed spread is
// reported separately, as mean +/- std and IQM with bootstrap intervals).
#pragma once

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "envs/env_config.h"
#include "nets/agent/agent_config.h"
#include "nets/training/run_directory.h"
#include "tools/eval/missions.h"
#include "tools/eval/sweep.h"
#include "tools/results/series.h"

namespace sdnav::tools {

// The library's own algorithms, which a budget trains (an algorithm a program registers is not
// part of the paper's budget).
inline const std::vector<std::string> kLearnedAlgorithms = [] {
  std::vector<std::string> names;
  for (const nets::Algorithm& a : nets::builtin_algorithms()) names.push_back(a.name);
  return names;
}();
inline const std::vector<std::string> kBaselines = {"straight", "apf"};
// The paper's worlds: what Table III, Fig. 8 and the seed table iterate.
inline const std::vector<std::string> kPaperEnvironments(envs::kPaperEnvPresets.begin(), envs::kPaperEnvPresets.end());
// The walls worlds (beyond the paper), which the paper budget also evaluates every model and
// baseline in, for a table and a figure of their own (tools/reproduce/wall_outputs.h). Their first
// kWallFlightMissions missions' trajectories are kept, so the figure can show a failure of apf's.
inline const std::vector<std::string> kWallEnvironments(envs::kWallEnvPresets.begin(), envs::kWallEnvPresets.end());
inline constexpr int kWallFlightMissions = 10;
// Controllers flown in the walls worlds alone (tables/walls.md and its figure), so that the paper's
// tables, figures and sweeps stay exactly as they were.
inline const std::vector<std::string> kWallBaselines = {"wallfollow"};
inline bool is_wall_environment(const std::string& env) {
  return std::find(kWallEnvironments.begin(), kWallEnvironments.end(), env) != kWallEnvironments.end();
}
inline const std::vector<SweepKind> kSweeps = {SweepKind::density, SweepKind::area, SweepKind::refresh};

// Fig. 11 of the paper: the three algorithms fly one task in ENV-I whose obstacles are re-drawn every
// x_f = 20 steps ("In the test, x_d = 0.4, x_a = 1, and x_f = 20"). The flights are filed as a world
// of their own, "dynamic", in eval/ and trajectories/; the figure picks one of the first few missions.
inline const std::string kDynamicFlights = "dynamic";
inline constexpr int kDynamicFlightRefresh = 20;
inline constexpr int kDynamicFlightMissions = 10;

std::string run_name(const std::string& algorithm, int seed);  // "sddpg_seed0"
std::filesystem::path run_dir(const std::filesystem::path& root, const std::string& algorithm, int seed);
std::filesystem::path eval_path(const std::filesystem::path& root, const std::string& env, const std::string& name);
std::filesystem::path trajectory_dir(const std::filesystem::path& root, const std::string& env, const std::string& name);
std::filesystem::path sweep_path(const std::filesystem::path& root, SweepKind kind, const std::string& name);
std::filesystem::path best_models_root(const std::filesystem::path& root);  // root/best

// Every seed's episode returns per algorithm, from runs/<algo>/seed_*/episodes.csv (rows in file order).
std::map<std::string, std::vector<std::vector<double>>> load_training_curves(const std::filesystem::path& root);

// Every run's validation.csv rows per algorithm, one list per seed that has the file.
std::map<std::string, std::vector<std::vector<nets::RunDirectory::Validation>>> load_validations(
    const std::filesystem::path& root);

// Every eval result of one environment, grouped by series (one per seed or baseline).
std::map<std::string, std::vector<EvalResult>> load_env_results(const std::filesystem::path& root, const std::string& env);

// Every sweep file of one kind, its entries grouped by series, then by x (one result per seed).
std::map<std::string, std::map<double, std::vector<EvalResult>>> load_sweep(const std::filesystem::path& root, SweepKind kind);

// The summary of the missions of several results (seeds) pooled.
EvalSummary pooled_summary(const std::vector<EvalResult>& results);

}  // namespace sdnav::tools
