// Whole figures: one chart, or a grid of panels with a shared legend, rendered to an image and
// written as PNG. The entry points that eval/figures/reproduce call.
#pragma once

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include <opencv2/core.hpp>

#include "tools/plot/bar_chart.h"
#include "tools/plot/line_chart.h"
#include "tools/plot/oblique_view.h"
#include "tools/plot/top_view.h"

namespace sdnav::tools::plot {

using Panel = std::variant<LineChart, BarChart, TopView, ObliqueView>;

struct RenderOptions {
  int width = 640;     // of one panel, at scale 1
  int height = 480;
  double scale = 1.0;  // multiplies every size: 2 or 3 for print
};

// Rows x cols panels, filled row by row; a figure title on top and one legend row for every
// series and marker of all panels at the bottom (the panels' own legends are turned off).
struct PanelGrid {
  std::string title;
  int rows = 2;
  int cols = 2;
  std::vector<Panel> panels;
  bool shared_legend = true;
};

// Image size of a figure: round(width * scale) x round(height * scale) for one panel; for a grid,
// cols x rows panels plus fixed strips (title, legend) that scale the same way.
cv::Size figure_size(const Panel& panel, const RenderOptions& options);
cv::Size figure_size(const PanelGrid& grid, const RenderOptions& options);

cv::Mat render(const Panel& panel, const RenderOptions& options = {});
cv::Mat render(const PanelGrid& grid, const RenderOptions& options = {});

// Draws one panel into `region` of an existing canvas.
void draw_panel(Canvas& canvas, cv::Rect region, const Panel& panel);

// PNG written atomically: encoded in memory, written to a temporary file in the same folder,
// flushed, renamed over `path`. Throws with the path on failure.
void write_png(const cv::Mat& image, const std::filesystem::path& path);

void save_png(const Panel& panel, const std::filesystem::path& path, const RenderOptions& options = {});
void save_png(const PanelGrid& grid, const std::filesystem::path& path, const RenderOptions& options = {});

}  // namespace sdnav::tools::plot
