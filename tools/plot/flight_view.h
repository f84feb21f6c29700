// The world's scenes and flights as the plain views the map figures draw (tools/plot/scene.h):
// the one conversion from envs/ types, shared by the paper's figures (tools/reproduce/paper_outputs.cpp)
// and the Python module's render() (tools/python/render.cpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "envs/scene.h"
#include "envs/trajectory.h"
#include "tools/plot/scene.h"

namespace sdnav::tools::plot {

// The world, the task and the obstacles of set `obstacle_set` of `scene`.
SceneView scene_view(const envs::Scene& scene, size_t obstacle_set = 0);
// The path of rows [0, up_to_row] (clamped to the rows there are); its outcome is the last row's
// event when that row ends the flight, else "" (a flight in progress).
PathView path_view(const std::string& series, const std::vector<envs::TrajectoryRow>& rows, size_t up_to_row);
// The obstacle set in force at `step`: the last whose from_step is at most `step`.
size_t set_in_force(const envs::Scene& scene, int step);

}  // namespace sdnav::tools::plot
