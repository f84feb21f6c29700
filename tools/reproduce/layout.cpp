// Paths of the reproduce layout and the loaders that read it back.
#include "tools/reproduce/layout.h"

#include <algorithm>
#include <stdexcept>

namespace sdnav::tools {

namespace fs = std::filesystem;

std::string run_name(const std::string& algorithm, int seed) { return algorithm + "_seed" + std::to_string(seed); }

fs::path run_dir(const fs::path& root, const std::string& algorithm, int seed) {
  return root / "runs" / algorithm / ("seed_" + std::to_string(seed));
}

fs::path eval_path(const fs::path& root, const std::string& env, const std::string& name) {
  return root / "eval" / env / (name + ".json");
}

fs::path trajectory_dir(const fs::path& root, const std::string& env, const std::string& name) {
  return root / "trajectories" / env / name;
}

fs::path sweep_path(const fs::path& root, SweepKind kind, const std::string& name) {
  return root / "sweeps" / std::string(to_string(kind)) / (name + ".json");
}

fs::path best_models_root(const fs::path& root) { return root / "best"; }

namespace {

std::vector<fs::path> sorted_entries(const fs::path& dir) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::map<std::string, std::vector<std::vector<double>>> load_training_curves(const fs::path& root) {
  std::map<std::string, std::vector<std::vector<double>>> out;
  for (const fs::path& algo : sorted_entries(root / "runs"))
    for (const fs::path& seed : sorted_entries(algo))
      if (fs::exists(seed / "episodes.csv")) {
        std::vector<double>& returns = out[algo.filename().string()].emplace_back();
        for (const nets::EpisodeRecord& r : nets::RunDirectory(seed.string()).episodes()) returns.push_back(r.episode_return);
      }
  return out;
}

std::map<std::string, std::vector<std::vector<nets::RunDirectory::Validation>>> load_validations(const fs::path& root) {
  std::map<std::string, std::vector<std::vector<nets::RunDirectory::Validation>>> out;
  for (const fs::path& algo : sorted_entries(root / "runs"))
    for (const fs::path& seed : sorted_entries(algo))
      if (fs::exists(seed / "validation.csv"))
        out[algo.filename().string()].push_back(nets::RunDirectory(seed.string()).validations());
  return out;
}

std::map<std::string, std::vector<EvalResult>> load_env_results(const fs::path& root, const std::string& env) {
  std::map<std::string, std::vector<EvalResult>> out;
  for (const fs::path& f : sorted_entries(root / "eval" / env))
    if (f.extension() == ".json") {
      EvalResult r = read_eval_json(f.string());
      out[r.series].push_back(std::move(r));
    }
  return out;
}

std::map<std::string, std::map<double, std::vector<EvalResult>>> load_sweep(const fs::path& root, SweepKind kind) {
  std::map<std::string, std::map<double, std::vector<EvalResult>>> out;
  for (const fs::path& f : sorted_entries(root / "sweeps" / std::string(to_string(kind))))
    if (f.extension() == ".json") {
      SweepResult s = read_sweep_json(f.string());
      if (s.kind != kind) throw std::runtime_error(f.string() + ": holds a " + std::string(to_string(s.kind)) + " sweep");
      for (SweepEntry& e : s.entries) out[e.result.series][e.x].push_back(std::move(e.result));
    }
  return out;
}

EvalSummary pooled_summary(const std::vector<EvalResult>& results) {
  std::vector<MissionRow> rows;
  for (const EvalResult& r : results) rows.insert(rows.end(), r.rows.begin(), r.rows.end());
  return summarize_missions(rows);
}

}  // namespace sdnav::tools
