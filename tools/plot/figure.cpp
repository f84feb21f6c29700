#include "tools/plot/figure.h"

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "core/base/files.h"
#include "tools/plot/legend.h"
#include "tools/plot/palette.h"
#include "tools/plot/scene_marks.h"

namespace sdnav::tools::plot {
namespace {

constexpr int kTitleStrip = 34;   // px at scale 1
constexpr int kLegendStrip = 36;

int scaled(int base, double scale) { return static_cast<int>(std::lround(base * scale)); }

void require_valid(const RenderOptions& o) {
  if (o.width < 50 || o.height < 50 || !(o.scale > 0.0) || !std::isfinite(o.scale)) {
    throw std::runtime_error("render: panel size must be at least 50x50 px and scale positive, got " +
                             std::to_string(o.width) + "x" + std::to_string(o.height) + " at scale " +
                             std::to_string(o.scale));
  }
}

cv::Mat blank(cv::Size size) { return cv::Mat(size, CV_8UC3, kBackground); }

Panel without_legend(Panel p) {
  std::visit([](auto& v) { v.legend = false; }, p);
  return p;
}

// Every series of every panel once, canonical order; then the scene markers.
std::vector<LegendEntry> shared_entries(const std::vector<Panel>& panels) {
  std::vector<std::string> keys;
  std::vector<LegendEntry> markers;
  Glyph series_glyph = Glyph::kLine;
  for (const auto& panel : panels) {
    if (const auto* l = std::get_if<LineChart>(&panel)) for (const auto& s : l->series) keys.push_back(s.key);
    if (const auto* b = std::get_if<BarChart>(&panel)) {
      for (const auto& s : b->series) keys.push_back(s.key);
      series_glyph = Glyph::kPatch;
    }
    const SceneView* scene = nullptr;
    const std::vector<PathView>* paths = nullptr;
    if (const auto* t = std::get_if<TopView>(&panel)) scene = &t->scene, paths = &t->paths;
    if (const auto* o = std::get_if<ObliqueView>(&panel)) scene = &o->scene, paths = &o->paths;
    if (scene) {
      for (const auto& p : *paths) keys.push_back(p.series);
      for (const auto& e : scene_legend(*scene, *paths)) {
        if (e.glyph != Glyph::kLine) add_unique(markers, e);
      }
    }
  }
  std::vector<LegendEntry> entries;
  for (const auto& key : canonical_order(keys)) {
    const SeriesStyle st = series_style(key);
    add_unique(entries, {st.display_name, st.color, series_glyph});
  }
  for (const auto& m : markers) add_unique(entries, m);
  return entries;
}

}  // namespace

cv::Size figure_size(const Panel&, const RenderOptions& o) {
  require_valid(o);
  return {scaled(o.width, o.scale), scaled(o.height, o.scale)};
}

cv::Size figure_size(const PanelGrid& g, const RenderOptions& o) {
  require_valid(o);
  if (g.rows < 1 || g.cols < 1 || g.panels.size() > static_cast<std::size_t>(g.rows * g.cols)) {
    throw std::runtime_error("panel grid: " + std::to_string(g.panels.size()) + " panels do not fit " +
                             std::to_string(g.rows) + "x" + std::to_string(g.cols));
  }
  const int title = g.title.empty() ? 0 : scaled(kTitleStrip, o.scale);
  const int legend = g.shared_legend ? scaled(kLegendStrip, o.scale) : 0;
  return {g.cols * scaled(o.width, o.scale), g.rows * scaled(o.height, o.scale) + title + legend};
}

void draw_panel(Canvas& c, cv::Rect region, const Panel& panel) {
  std::visit(
      [&](const auto& p) {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, LineChart>) draw_line_chart(c, region, p);
        if constexpr (std::is_same_v<T, BarChart>) draw_bar_chart(c, region, p);
        if constexpr (std::is_same_v<T, TopView>) draw_top_view(c, region, p);
        if constexpr (std::is_same_v<T, ObliqueView>) draw_oblique_view(c, region, p);
      },
      panel);
}

cv::Mat render(const Panel& panel, const RenderOptions& o) {
  cv::Mat image = blank(figure_size(panel, o));
  Canvas c(image, o.scale);
  draw_panel(c, {0, 0, image.cols, image.rows}, panel);
  return image;
}

cv::Mat render(const PanelGrid& g, const RenderOptions& o) {
  cv::Mat image = blank(figure_size(g, o));
  Canvas c(image, o.scale);
  const int title = g.title.empty() ? 0 : scaled(kTitleStrip, o.scale);
  if (!g.title.empty()) {
    c.text(g.title, {image.cols / 2.0, title / 2.0}, TextRole::kFigureTitle, HAlign::kCenter, VAlign::kMiddle, kInk);
  }
  const int pw = scaled(o.width, o.scale);
  const int ph = scaled(o.height, o.scale);
  for (std::size_t i = 0; i < g.panels.size(); ++i) {
    const int row = static_cast<int>(i) / g.cols;
    const int col = static_cast<int>(i) % g.cols;
    const cv::Rect region(col * pw, title + row * ph, pw, ph);
    Canvas panel_canvas = c.clipped(region);
    draw_panel(panel_canvas, region, g.shared_legend ? without_legend(g.panels[i]) : g.panels[i]);
  }
  if (g.shared_legend) {
    const std::vector<LegendEntry> entries = shared_entries(g.panels);
    const cv::Size size = legend_size(c, entries, LegendLayout::kRow);
    const int strip = scaled(kLegendStrip, o.scale);
    const cv::Point tl(std::max(0, (image.cols - size.width) / 2), image.rows - strip + (strip - size.height) / 2);
    draw_legend(c, entries, tl, LegendLayout::kRow);
  }
  return image;
}

void write_png(const cv::Mat& image, const std::filesystem::path& path) {
  std::vector<std::uint8_t> bytes;
  // Full zlib effort: figures are few, and anti-aliased charts shrink by about half.
  const std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, 9};
  if (image.empty() || !cv::imencode(".png", image, bytes, params)) {
    throw std::runtime_error("write_png: cannot encode the image for " + path.string());
  }
  base::write_file_atomic(path.string(), {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
}

void save_png(const Panel& panel, const std::filesystem::path& path, const RenderOptions& o) {
  write_png(render(panel, o), path);
}

void save_png(const PanelGrid& grid, const std::filesystem::path& path, const RenderOptions& o) {
  write_png(render(grid, o), path);
}

}  // namespace sdnav::tools::plot
