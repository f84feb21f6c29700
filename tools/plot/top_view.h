// Top view of a scene, to scale: obstacles shaded by height (with a height colour bar), the
// world boundary, flown paths coloured per algorithm, start (red) and goal (green), axes in
// metres. Fig. 6 (a)-(c), Fig. 8, and each snapshot panel of Fig. 11.
#pragma once

#include <string>
#include <vector>

#include "tools/plot/axes.h"
#include "tools/plot/canvas.h"
#include "tools/plot/scene.h"

namespace sdnav::tools::plot {

struct TopView {
  std::string title;
  SceneView scene;
  std::vector<PathView> paths;
  bool legend = true;      // a row under the map: series, start, goal, end markers
  bool height_bar = true;  // obstacle height colour bar at the right of the map
};

// Returns the map's axes (metres to pixels).
Axes draw_top_view(Canvas& canvas, cv::Rect region, const TopView& view);

}  // namespace sdnav::tools::plot
