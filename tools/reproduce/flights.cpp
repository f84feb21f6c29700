#include "tools/reproduce/flights.h"

#include "envs/scene_io.h"
#include "tools/eval/missions.h"
#include "tools/plot/flight_view.h"
#include "tools/reproduce/layout.h"

namespace sdnav::tools {

namespace fs = std::filesystem;

std::optional<Flight> read_flight(const fs::path& dir, const std::string& series) {
  if (!fs::exists(dir / "scene.json") || !fs::exists(dir / "trajectory.csv")) return std::nullopt;
  return Flight{series, envs::read_scene_json((dir / "scene.json").string()),
                envs::read_trajectory_csv((dir / "trajectory.csv").string())};
}

std::optional<Flight> load_flight(const fs::path& root, const std::string& env, const std::string& name, int mission) {
  return read_flight(mission_dir(trajectory_dir(root, env, name).string(), 0, mission), series_of(name));
}

std::vector<std::string> flight_names(bool learned_only) {
  std::vector<std::string> names;
  for (const auto& a : kLearnedAlgorithms) names.push_back(run_name(a, 0));
  if (!learned_only) names.insert(names.end(), kBaselines.begin(), kBaselines.end());
  // Flown in the walls worlds only: elsewhere they have no flights, and load_flights skips them.
  if (!learned_only) names.insert(names.end(), kWallBaselines.begin(), kWallBaselines.end());
  return names;
}

std::vector<Flight> load_flights(const fs::path& root, const std::string& env, bool learned_only, int mission) {
  std::vector<Flight> out;
  for (const auto& n : flight_names(learned_only))
    if (auto f = load_flight(root, env, n, mission)) out.push_back(std::move(*f));
  return out;
}

plot::TopView top_view(const std::string& title, const std::vector<Flight>& flights) {
  plot::TopView v;
  v.title = title;
  v.scene = plot::scene_view(flights.front().scene);
  for (const Flight& f : flights) v.paths.push_back(plot::path_view(f.series, f.rows, f.rows.size()));
  return v;
}

}  // namespace sdnav::tools
