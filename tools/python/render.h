// UavEnv.render(): the top view of the current flight, drawn by the figures' own map code
// (tools/plot/top_view.h) into an RGB image, as Gymnasium's render_mode "rgb_array" returns it.
#pragma once

#include <cstdint>
#include <vector>

#include "envs/scene.h"
#include "envs/trajectory.h"

namespace sdnav::python {

// The image size: a Gymnasium frame has a fixed size; this one is the figures' panel size.
inline constexpr int kRenderWidth = 640;
inline constexpr int kRenderHeight = 480;

// Draws `scene` with the obstacle set in force at the last row, the path flown so far (rows since
// the reset) and its end marker, into `rgb`: kRenderHeight x kRenderWidth x 3 bytes, row-major.
// Touches no Python object (it runs with the GIL released).
void draw_flight_rgb(const envs::Scene& scene, const std::vector<envs::TrajectoryRow>& rows, std::uint8_t* rgb);

}  // namespace sdnav::python
