// Generalisation sweeps (Fig. 9, Fig. 10, Table IV): the evaluation protocol repeated for a set of
// policies while one world setting varies: obstacle density x_d, area factor x_a or refresh
// interval x_f. All other settings come from the base world (default ENV-I, the training world).
// One sweep is one JSON file (every entry with its mission rows) and one CSV (one row per entry).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tools/eval/missions.h"

namespace sdnav::tools {

enum class SweepKind { density, area, refresh };
std::string_view to_string(SweepKind kind);        // "density" | "area" | "refresh"
SweepKind sweep_kind_from_string(std::string_view text);  // throws naming the text
std::string sweep_axis_label(SweepKind kind);       // "Obstacle density x_d", ...

// The paper's ranges: x_d 0.2..0.8 step 0.1, x_a 1, 2, 4, 6, 8, x_f 10..50 step 10.
std::vector<double> default_sweep_values(SweepKind kind);
// base with the swept setting set to x; throws naming x when it is out of range.
envs::EnvConfig apply_sweep_value(envs::EnvConfig base, SweepKind kind, double x);

struct SweepEntry {
  double x = 0;
  EvalResult result;  // result.series names the policy's palette key
};

struct SweepResult {
  SweepKind kind = SweepKind::density;
  std::string base_env;  // preset name of the base world
  std::vector<double> values;
  std::vector<SweepEntry> entries;  // policy-major, then x in `values` order
};

// Runs every policy at every value (same protocol and seeds at each point).
SweepResult run_sweep(const std::vector<nets::Policy*>& policies, const envs::EnvConfig& base, const std::string& base_env,
                      SweepKind kind, const std::vector<double>& values, const EvalProtocol& protocol,
                      const MissionProgress& progress = {});

nlohmann::json to_json(const SweepResult& sweep);
SweepResult sweep_from_json(const nlohmann::json& j);  // throws naming a malformed key
// series,policy,x,missions,success,success_lo,success_hi,collision,...,mean_path_length,...
std::string sweep_csv(const SweepResult& sweep);
void write_sweep_files(const std::string& json_path, const SweepResult& sweep);  // JSON + CSV beside it
SweepResult read_sweep_json(const std::string& path);

}  // namespace sdnav::tools
