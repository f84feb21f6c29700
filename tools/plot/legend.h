// Legend boxes: one entry per series (a glyph in the series colour and its display name),
// stacked vertically inside a chart or laid out in one row under a multi-panel figure.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "tools/plot/canvas.h"

namespace sdnav::tools::plot {

enum class Glyph { kLine, kPatch, kDot, kCross };

struct LegendEntry {
  std::string label;
  cv::Scalar color;
  Glyph glyph = Glyph::kLine;
};

enum class LegendLayout { kColumn, kRow };

// Size of the boxed legend, padding included.
cv::Size legend_size(const Canvas& canvas, const std::vector<LegendEntry>& entries,
                     LegendLayout layout);
void draw_legend(Canvas& canvas, const std::vector<LegendEntry>& entries, cv::Point top_left,
                 LegendLayout layout);

// Top-left corner for a legend of `size` inside `area`: of the four corners, the one whose box
// covers the fewest `occupied` points (data already drawn), preferring upper right on ties.
cv::Point place_legend(cv::Rect2d area, cv::Size size, const std::vector<cv::Point2d>& occupied,
                       double inset);

// Appends points every few pixels along a polyline, so a legend placed by place_legend avoids
// the segments between vertices too.
void add_samples(std::vector<cv::Point2d>& occupied, const std::vector<cv::Point2d>& polyline,
                 double spacing_px);

// Adds an entry unless one with the same label is already there (several paths of one series).
void add_unique(std::vector<LegendEntry>& entries, const LegendEntry& entry);

// The entry of a chart's series: the palette's colour of `key`, and `label` or, when it is empty,
// the palette's display name.
LegendEntry series_entry(const std::string& key, const std::string& label, Glyph glyph);

// The entries in one column at the corner of `area` that hides the fewest `occupied` points.
void draw_column_legend(Canvas& canvas, const std::vector<LegendEntry>& entries, cv::Rect2d area,
                        const std::vector<cv::Point2d>& occupied);

// A chart's legend: one entry per distinct label of `series` (anything with a palette `key` and a
// `label`), as draw_column_legend places it.
template <class Series>
void draw_series_legend(Canvas& canvas, const std::vector<Series>& series, Glyph glyph, cv::Rect2d area,
                        const std::vector<cv::Point2d>& occupied) {
  std::vector<LegendEntry> entries;
  for (const auto& s : series) add_unique(entries, series_entry(s.key, s.label, glyph));
  draw_column_legend(canvas, entries, area, occupied);
}

}  // namespace sdnav::tools::plot
