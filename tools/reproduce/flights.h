// The recorded flights of a reproduce folder (trajectories/<ENV>/<name>/scene_SS/mission_MMM/) as the
// map figures draw them: the paper's (tools/reproduce/paper_outputs.h), the walls worlds'
// (tools/reproduce/wall_outputs.h) and `sdnav figures --flights`.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "envs/scene.h"
#include "envs/trajectory.h"
#include "tools/plot/top_view.h"

namespace sdnav::tools {

struct Flight {
  std::string series;
  envs::Scene scene;
  std::vector<envs::TrajectoryRow> rows;
};

// The flight saved in `dir` (scene.json + trajectory.csv), or nothing when either file is missing.
std::optional<Flight> read_flight(const std::filesystem::path& dir, const std::string& series);

// One mission of the first scene of `env`'s evaluation by `name` (a run name or a baseline).
std::optional<Flight> load_flight(const std::filesystem::path& root, const std::string& env, const std::string& name,
                                  int mission = 0);

// The names whose flights the map figures draw: the seed-0 model of each learned algorithm, then
// (unless learned_only) the baselines.
std::vector<std::string> flight_names(bool learned_only);

// Mission `mission` as each of flight_names() flew it, those that were recorded.
std::vector<Flight> load_flights(const std::filesystem::path& root, const std::string& env, bool learned_only,
                                 int mission = 0);

// A top view of the first flight's scene (its first obstacle set) with every flight's path.
plot::TopView top_view(const std::string& title, const std::vector<Flight>& flights);

}  // namespace sdnav::tools
