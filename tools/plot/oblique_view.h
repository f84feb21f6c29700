// A projected 3-D view of a scene (Fig. 6 (d)): an orthographic view from a chosen azimuth and
// elevation, obstacle prisms as shaded filled polygons painted back to front, the airspace as a
// light wire box, and the flown paths with their altitude (plus their shadow on the ground).
#pragma once

#include <string>
#include <vector>

#include "tools/plot/canvas.h"
#include "tools/plot/scene.h"

namespace sdnav::tools::plot {

struct ObliqueView {
  std::string title;
  SceneView scene;
  std::vector<PathView> paths;
  double azimuth_deg = -60.0;   // direction from the scene to the viewer, from +x, counter-clockwise
  double elevation_deg = 30.0;  // viewer above the ground plane
  // Vertical exaggeration: obstacles of 30-240 m in a 1800 m world look flat at 1:1. The z axis
  // is labelled in true metres whatever the factor.
  double z_scale = 2.0;
  bool legend = true;
};

void draw_oblique_view(Canvas& canvas, cv::Rect region, const ObliqueView& view);

}  // namespace sdnav::tools::plot
