#include "tools/plot/legend.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "tools/plot/palette.h"

namespace sdnav::tools::plot {
namespace {

constexpr double kPad = 6.0;        // inside the box
constexpr double kGlyphWidth = 22.0;
constexpr double kGlyphGap = 6.0;   // glyph to label
constexpr double kRowGap = 4.0;     // between entries of a column
constexpr double kColumnGap = 16.0; // between entries of a row
constexpr double kLegendInset = 6.0; // a chart's legend from the plot area's edge

int row_height(const Canvas& c) { return std::max(c.text_size("Hg", TextRole::kLegend).height, c.px(10)); }

int entry_width(const Canvas& c, const LegendEntry& e) {
  return static_cast<int>(c.pxd(kGlyphWidth + kGlyphGap)) + c.text_size(e.label, TextRole::kLegend).width;
}

void draw_glyph(Canvas& c, const LegendEntry& e, cv::Point2d left_mid) {
  const double w = c.pxd(kGlyphWidth);
  const cv::Point2d mid(left_mid.x + w / 2, left_mid.y);
  switch (e.glyph) {
    case Glyph::kLine:
      c.line(left_mid, {left_mid.x + w, left_mid.y}, e.color, 2.0);
      break;
    case Glyph::kPatch: {
      const double h = c.pxd(5.0);
      c.fill_rect({left_mid.x + c.pxd(3), left_mid.y - h, w - c.pxd(6), 2 * h}, e.color);
      break;
    }
    case Glyph::kDot:
      c.disc(mid, 4.5, e.color, kInk);
      break;
    case Glyph::kCross:
      c.cross(mid, 4.0, e.color, 2.0);
      break;
  }
}

}  // namespace

cv::Size legend_size(const Canvas& c, const std::vector<LegendEntry>& entries, LegendLayout layout) {
  const int pad = c.px(kPad);
  const int rh = row_height(c);
  int w = 0;
  int h = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int ew = entry_width(c, entries[i]);
    if (layout == LegendLayout::kColumn) {
      w = std::max(w, ew);
      h += rh + (i > 0 ? c.px(kRowGap) : 0);
    } else {
      w += ew + (i > 0 ? c.px(kColumnGap) : 0);
      h = rh;
    }
  }
  return {w + 2 * pad, h + 2 * pad};
}

void draw_legend(Canvas& c, const std::vector<LegendEntry>& entries, cv::Point top_left,
                 LegendLayout layout) {
  if (entries.empty()) return;
  const cv::Size size = legend_size(c, entries, layout);
  const cv::Rect2d box(top_left, size);
  c.fill_rect(box, kBackground);
  c.stroke_rect(box, cv::Scalar(170, 170, 170), 1.0);
  const int pad = c.px(kPad);
  const int rh = row_height(c);
  double x = top_left.x + pad;
  double y = top_left.y + pad;
  for (const auto& e : entries) {
    const cv::Point2d left_mid(x, y + rh / 2.0);
    draw_glyph(c, e, left_mid);
    c.text(e.label, {x + c.pxd(kGlyphWidth + kGlyphGap), y + rh / 2.0}, TextRole::kLegend,
           HAlign::kLeft, VAlign::kMiddle, kInk);
    if (layout == LegendLayout::kColumn) {
      y += rh + c.px(kRowGap);
    } else {
      x += entry_width(c, e) + c.px(kColumnGap);
    }
  }
}

cv::Point place_legend(cv::Rect2d area, cv::Size size, const std::vector<cv::Point2d>& occupied,
                       double inset) {
  const double left = area.x + inset;
  const double right = area.x + area.width - inset - size.width;
  const double top = area.y + inset;
  const double bottom = area.y + area.height - inset - size.height;
  // Preference order on ties: upper right, upper left, lower right, lower left.
  const std::array<cv::Point2d, 4> corners = {cv::Point2d{right, top}, {left, top}, {right, bottom},
                                              {left, bottom}};
  std::size_t best = 0;
  std::size_t best_count = SIZE_MAX;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const cv::Rect2d box(corners[i], cv::Size2d(size));
    const auto count = static_cast<std::size_t>(
        std::count_if(occupied.begin(), occupied.end(), [&](const cv::Point2d& p) { return box.contains(p); }));
    if (count < best_count) {
      best = i;
      best_count = count;
    }
  }
  return {static_cast<int>(corners[best].x), static_cast<int>(corners[best].y)};
}

void add_samples(std::vector<cv::Point2d>& occupied, const std::vector<cv::Point2d>& polyline,
                 double spacing_px) {
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    occupied.push_back(polyline[i]);
    if (i + 1 == polyline.size()) break;
    const cv::Point2d d = polyline[i + 1] - polyline[i];
    const int steps = static_cast<int>(std::hypot(d.x, d.y) / std::max(1.0, spacing_px));
    for (int k = 1; k < steps; ++k) occupied.push_back(polyline[i] + d * (static_cast<double>(k) / steps));
  }
}

void add_unique(std::vector<LegendEntry>& entries, const LegendEntry& entry) {
  for (const auto& e : entries) {
    if (e.label == entry.label) return;
  }
  entries.push_back(entry);
}

LegendEntry series_entry(const std::string& key, const std::string& label, Glyph glyph) {
  const SeriesStyle style = series_style(key);
  return {label.empty() ? style.display_name : label, style.color, glyph};
}

void draw_column_legend(Canvas& c, const std::vector<LegendEntry>& entries, cv::Rect2d area,
                        const std::vector<cv::Point2d>& occupied) {
  const cv::Size size = legend_size(c, entries, LegendLayout::kColumn);
  draw_legend(c, entries, place_legend(area, size, occupied, c.pxd(kLegendInset)), LegendLayout::kColumn);
}

}  // namespace sdnav::tools::plot
