// The memory kinds "local_map", "local_map_wide", "local_map_coarse" and "local_map_goal": a coarse
// map around the UAV built from its own range readings and motion, the learned answer to the walls
// worlds' dead ends (issue 37) that the paper's observation cannot show (inside a courtyard and
// outside it look the same to 12 rays).
//
// Every step it decodes the observation with the world's scales into the UAV's pose relative to
// the goal (goal distance, bearing and heading give it; no absolute position is needed) and keeps
// the points its rays hit and the points it flew through (the last `hits` and `steps` of them,
// LocalMapShape). Its columns are two `cells` x `cells` grids of `cell`-metre cells centred on the
// UAV as it stood at the last step remembered, turned with its heading (rows ahead, columns to the
// left) or, in the goal's frame, with the way to the goal (rows toward it): 1 where a remembered
// hit lies in a cell, then 1 where the UAV has been; zeros at a mission's first step. The map lags one step: it is built when the step's observation is
// remembered, before the next is seen.
#pragma once

#include "nets/memory/actor_memory.h"

namespace sdnav::nets {

// Which way a map's rows point: along the UAV's heading, or from the UAV toward the goal.
enum class MapFrame { uav, goal };

// A map's shape: cells per side, a cell's side in metres, how many hits and flown points it
// remembers, and its frame. Each shape is a kind of its own (its name says it), so a model file's
// kind rebuilds it.
struct LocalMapShape {
  int cells;
  double cell;
  int hits;
  int steps;
  MapFrame frame = MapFrame::uav;
};
// "local_map": 5 x 5 cells of 60 m, 300 m across (the rays reach 2 x 100 m), the last 1200 hits
// and 300 steps.
inline constexpr LocalMapShape kLocalMap{5, 60.0, 1200, 300};
// "local_map_wide": 9 x 9 cells of 100 m, 900 m across, half the world's side, so that a wall the
// UAV has followed stays on the map when it turns back along it; every hit (12 rays x 300 steps)
// and step of a mission.
inline constexpr LocalMapShape kWideLocalMap{9, 100.0, 3600, 300};
// "local_map_coarse": local_map's 5 x 5 cells (its 50 columns) at twice the side, 600 m across, so
// that a loop 300 m wide still lands on cells the UAV has flown; every hit and step of a mission.
inline constexpr LocalMapShape kCoarseLocalMap{5, 120.0, 3600, 300};
// "local_map_goal": local_map's size in the goal's frame, so that a wall between the UAV and the
// goal lies in the same cells whichever way the UAV faces.
inline constexpr LocalMapShape kGoalLocalMap{5, 60.0, 1200, 300, MapFrame::goal};

MemoryKind local_map_kind();
MemoryKind wide_local_map_kind();
MemoryKind coarse_local_map_kind();
MemoryKind goal_local_map_kind();

}  // namespace sdnav::nets
