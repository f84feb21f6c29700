// The memory kind "local_map": a coarse map around the UAV built from its own range readings and
// motion, the learned answer to the walls worlds' dead ends (issue 37) that the paper's
// observation cannot show (inside a courtyard and outside it look the same to 12 rays).
//
// Every step it decodes the observation with the world's scales into the UAV's pose relative to
// the goal (goal distance, bearing and heading give it; no absolute position is needed) and keeps
// the points its rays hit and the points it flew through (the last kRememberedHits and
// kRememberedSteps of them). Its columns are two kMapCells x kMapCells grids of kMapCell-metre
// cells centred on the UAV as it stood at the last step remembered, turned with its heading
// (rows ahead, columns to the left): 1 where a remembered hit lies in a cell, then 1 where the
// UAV has been; zeros at a mission's first step. The map lags one step: it is built when the
// step's observation is remembered, before the next is seen.
#pragma once

#include "nets/memory/actor_memory.h"

namespace sdnav::nets {

inline constexpr int kMapCells = 5;         // per side
inline constexpr double kMapCell = 60.0;    // m: the 5 x 5 grid spans 300 m, the rays 2 x 100
inline constexpr int kRememberedHits = 1200;
inline constexpr int kRememberedSteps = 300;

MemoryKind local_map_kind();

}  // namespace sdnav::nets
