// Cartesian axes: the data-to-pixel transform of a plot area, its ticks, and the frame around it
// (spines, ticks, tick labels, axis labels, title). The margins around the plot area are
// measured from the text that goes into them, so no label is ever clipped.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tools/plot/canvas.h"
#include "tools/plot/ticks.h"

namespace sdnav::tools::plot {

struct AxisSpec {
  std::string label;                 // with units, e.g. "Path length (m)"
  std::optional<double> min, max;    // fixed limits; unset: nice limits around the data
  int target_ticks = 5;
};

// Data extent along one axis; empty() until a value is added.
struct Extent {
  double lo = 0.0;
  double hi = 0.0;
  bool any = false;
  void add(double v);
  bool empty() const { return !any; }
};

struct AxesSpec {
  std::string title;
  AxisSpec x, y;
  std::vector<std::string> x_categories;  // non-empty: a categorical x axis at 0 .. n-1
  bool equal_aspect = false;              // one data unit is as long on both axes (maps)
  bool grid = true;
};

struct Axes {
  cv::Rect2d area;  // the plot area, image pixels
  Ticks x_ticks, y_ticks;
  std::vector<std::string> x_categories;

  double px_x(double x) const { return area.x + (x - x_lo_) * sx_; }
  double px_y(double y) const { return area.y + area.height - (y - y_lo_) * sy_; }
  cv::Point2d to_pixel(double x, double y) const { return {px_x(x), px_y(y)}; }
  double pixels_per_x() const { return sx_; }
  double pixels_per_y() const { return sy_; }
  cv::Rect clip_rect() const;  // integer plot area for clipping
  // Maps the tick limits onto `plot_area`.
  void set_area(cv::Rect2d plot_area);

 private:
  double x_lo_ = 0.0, y_lo_ = 0.0, sx_ = 1.0, sy_ = 1.0;
};

// Chooses ticks for the extents (or the fixed limits), then the margins inside `region`.
Axes layout_axes(const Canvas& canvas, cv::Rect region, const AxesSpec& spec, Extent x, Extent y);

void draw_grid(Canvas& canvas, const Axes& axes, const AxesSpec& spec);
void draw_frame(Canvas& canvas, const Axes& axes, const AxesSpec& spec);

}  // namespace sdnav::tools::plot
