// The chart library: each figure kind renders from a small fixture into an image of the expected
// size with its data drawn where the data is (pixel checks inside the plot area), ticks are
// 1-2-5 numbers covering the range, scale 2 doubles the size.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <stdexcept>
#include <unistd.h>

#include "tests/tools/metric_fixtures.h"
#include "tools/plot/figure.h"
#include "tools/plot/palette.h"
#include "tools/plot/paper_figures.h"
#include "tools/plot/ticks.h"

namespace sdnav::tools::plot {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json load_fixture(const std::string& name) {
  std::ifstream in(fs::path(SDNAV_TEST_DATA_DIR) / "plot" / name);
  if (!in) throw std::runtime_error("missing fixture " + name);
  return json::parse(in);
}

SceneView scene_from(const json& j) {
  SceneView s;
  s.x_min = j["world"]["x_min"];
  s.y_min = j["world"]["y_min"];
  s.size_x = j["world"]["size_x"];
  s.size_y = j["world"]["size_y"];
  s.ceiling = j["world"]["ceiling"];
  s.start = j["start"].get<Point3>();
  s.goal = j["goal"].get<Point3>();
  for (const auto& o : j["obstacles"]) {
    ObstacleView v;
    v.shape = o["shape"] == "box" ? ObstacleShape::kBox : ObstacleShape::kCircle;
    v.x = o["x"];
    v.y = o["y"];
    v.radius_or_half = v.shape == ObstacleShape::kBox ? o["half"].get<double>() : o["radius"].get<double>();
    v.height = o["height"];
    v.yaw = o.value("yaw", 0.0);
    s.obstacles.push_back(v);
  }
  return s;
}

std::vector<PathView> paths_from(const json& j) {
  std::vector<PathView> paths;
  for (const auto& p : j["paths"]) paths.push_back({p["series"], "", p["points"].get<std::vector<Point3>>(), p["outcome"]});
  return paths;
}

LineChart sweep_chart() {
  const json j = load_fixture("sweep.json");
  LineChart chart;
  chart.axes.title = "Success rate vs density";
  chart.axes.x.label = j["x_label"];
  chart.axes.y.label = j["y_label"];
  chart.axes.y.min = 0.0;
  chart.axes.y.max = 100.0;
  for (const auto& s : j["series"]) {
    chart.series.push_back({s["key"], "", j["x"], s["y"], s["lo"], s["hi"], true});
  }
  return chart;
}

int distance(const cv::Vec3b& p, const cv::Scalar& c) {
  return std::max({std::abs(p[0] - static_cast<int>(c[0])), std::abs(p[1] - static_cast<int>(c[1])),
                   std::abs(p[2] - static_cast<int>(c[2]))});
}

// A pixel within `radius` of `at` has `color` (to `tolerance` per channel): anti-aliasing
// blends the edges, so a line is looked for around its centre.
bool color_near(const cv::Mat& img, cv::Point2d at, const cv::Scalar& color, int radius = 2, int tolerance = 30) {
  const int cx = static_cast<int>(std::lround(at.x));
  const int cy = static_cast<int>(std::lround(at.y));
  for (int y = cy - radius; y <= cy + radius; ++y) {
    for (int x = cx - radius; x <= cx + radius; ++x) {
      if (x >= 0 && y >= 0 && x < img.cols && y < img.rows && distance(img.at<cv::Vec3b>(y, x), color) <= tolerance) return true;
    }
  }
  return false;
}

int count_color(const cv::Mat& img, cv::Rect r, const cv::Scalar& color, int tolerance = 30) {
  r &= cv::Rect(0, 0, img.cols, img.rows);
  int n = 0;
  for (int y = r.y; y < r.y + r.height; ++y) {
    for (int x = r.x; x < r.x + r.width; ++x) n += distance(img.at<cv::Vec3b>(y, x), color) <= tolerance;
  }
  return n;
}

bool all_background(const cv::Mat& img, cv::Point2d at, int radius = 3) {
  return count_color(img, {static_cast<int>(at.x) - radius, static_cast<int>(at.y) - radius, 2 * radius + 1, 2 * radius + 1},
                     kBackground, 0) == (2 * radius + 1) * (2 * radius + 1);
}

cv::Mat blank(int w = 640, int h = 480) { return cv::Mat(h, w, CV_8UC3, kBackground); }

// ---- ticks ------------------------------------------------------------------------------

bool is_one_two_five(double step) {
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  return std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9;
}

TEST(Ticks, NiceStepsCoverTheRange) {
  const double ranges[][2] = {{0, 1}, {0, 100}, {-812.3, 95.1}, {0.2, 0.8}, {1, 2000}, {847.7, 905.3},
                              {-0.003, 0.017}, {3, 3.0001}, {1e5, 7.3e5}};
  for (const auto& r : ranges) {
    const Ticks t = nice_ticks(r[0], r[1]);
    EXPECT_TRUE(is_one_two_five(t.step)) << r[0] << ".." << r[1] << " step " << t.step;
    EXPECT_LE(t.lo, r[0]);
    EXPECT_GE(t.hi, r[1]);
    EXPECT_GE(t.values.size(), 3u);
    EXPECT_LE(t.values.size(), 12u);
    EXPECT_DOUBLE_EQ(t.values.front(), t.lo);
    EXPECT_NEAR(t.values.back(), t.hi, 1e-9 * std::max(1.0, std::abs(t.hi)));
    for (double v : t.values) EXPECT_NEAR(v / t.step, std::round(v / t.step), 1e-6);
  }
}

TEST(Ticks, KnownExamples) {
  const Ticks a = nice_ticks(0, 100);
  EXPECT_DOUBLE_EQ(a.step, 20);
  EXPECT_EQ(a.values.size(), 6u);
  const Ticks b = nice_ticks(1, 2000);
  EXPECT_DOUBLE_EQ(b.step, 500);
  EXPECT_DOUBLE_EQ(b.lo, 0);
  EXPECT_DOUBLE_EQ(b.hi, 2000);
  const Ticks c = nice_ticks(0.2, 0.8);
  EXPECT_DOUBLE_EQ(c.step, 0.1);
  EXPECT_EQ(c.decimals, 1);
  EXPECT_EQ(format_tick(c.values[1], c.decimals), "0.3");
  EXPECT_EQ(format_tick(-1e-17, 1), "0.0");
  EXPECT_EQ(format_tick(-2.5, 1), "-2.5");
  const Ticks d = ticks_within(0, 1800, 5);
  EXPECT_DOUBLE_EQ(d.step, 500);
  EXPECT_DOUBLE_EQ(d.values.back(), 1500);
  EXPECT_DOUBLE_EQ(d.hi, 1800);
  EXPECT_THROW(nice_ticks(0, INFINITY), std::runtime_error);
}

TEST(Text, NonAsciiBecomesReadableAscii) {
  EXPECT_EQ(hershey_safe("mean \u00B1 std"), "mean +/- std");
  EXPECT_EQ(hershey_safe("30\u00B0 \u2013 x"), "30 deg - x");
  EXPECT_EQ(hershey_safe("\u4E2D"), "?");
  EXPECT_EQ(hershey_safe("plain"), "plain");
}

// ---- palette ----------------------------------------------------------------------------

TEST(Palette, KnownSeriesHaveDistinctColoursAndNames) {
  std::set<std::vector<double>> colours;
  for (const auto& key : known_series_keys()) {
    const SeriesStyle s = series_style(key);
    colours.insert({s.color[0], s.color[1], s.color[2]});
    EXPECT_GT(distance(cv::Vec3b(s.color[0], s.color[1], s.color[2]), kStartColor), 60) << key;
    EXPECT_GT(distance(cv::Vec3b(s.color[0], s.color[1], s.color[2]), kGoalColor), 60) << key;
  }
  EXPECT_EQ(colours.size(), known_series_keys().size());
  EXPECT_EQ(series_style("sddpg").display_name, "SDDPG-NAV");
  EXPECT_EQ(series_style("apf").display_name, "APF");
  EXPECT_EQ(series_style("my-variant").display_name, "my-variant");
  EXPECT_EQ(series_style("my-variant").color, series_style("my-variant").color);
  EXPECT_EQ(canonical_order({"x", "td3", "sddpg"}), (std::vector<std::string>{"sddpg", "td3", "x"}));
  // A model with a memory is its algorithm's variant, named after both.
  EXPECT_EQ(series_style("sddpg+local_map").display_name, "SDDPG-NAV + local map");
  EXPECT_EQ(series_style("td3+previous_action").display_name, "TD3 + previous action");
}

// ---- line chart -------------------------------------------------------------------------

TEST(LineChart, MovingAverageAndSeedBand) {
  EXPECT_EQ(moving_average({1, 2, 3, 4, 5}, 2), (std::vector<double>{1, 1.5, 2.5, 3.5, 4.5}));
  EXPECT_EQ(moving_average({1, 2, 3}, 1), (std::vector<double>{1, 2, 3}));
  EXPECT_THROW(moving_average({1.0}, 0), std::runtime_error);
  const LineSeries s = series_over_seeds("td3", {0, 1}, {{1, 3}, {3, 5}}, 1);
  EXPECT_EQ(s.y, (std::vector<double>{2, 4}));
  EXPECT_NEAR(s.band_hi[0] - s.y[0], std::sqrt(2.0), 1e-12);  // sample std of {1, 3}
  EXPECT_THROW(series_over_seeds("td3", {0, 1}, {{1, 3}, {3}}, 1), std::runtime_error);
}

TEST(LineChart, DrawsEachSeriesWhereItsDataIs) {
  const LineChart chart = sweep_chart();
  cv::Mat img = blank();
  Canvas canvas(img, 1.0);
  const Axes axes = draw_line_chart(canvas, {0, 0, 640, 480}, chart);
  EXPECT_GT(axes.area.width, 400);
  EXPECT_GT(axes.area.height, 300);
  for (const auto& s : chart.series) {
    const cv::Scalar color = series_style(s.key).color;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      EXPECT_TRUE(color_near(img, axes.to_pixel(s.x[i], s.y[i]), color)) << s.key << " point " << i;
    }
    // Between two points, on the segment.
    EXPECT_TRUE(color_near(img, axes.to_pixel((s.x[1] + s.x[2]) / 2, (s.y[1] + s.y[2]) / 2), color)) << s.key;
  }
  // Below every band: plain background.
  EXPECT_TRUE(all_background(img, axes.to_pixel(0.55, 15)));  // between grid lines
  // The band is a tint of the series colour: neither white nor the full colour.
  // At x = 0.65 (between grid lines) td3's band runs from 67 to 78.25 around its line at 73.
  const cv::Vec3b band = img.at<cv::Vec3b>(cv::Point(axes.to_pixel(0.65, 68.5)));
  EXPECT_GT(distance(band, kBackground), 10);
  EXPECT_GT(distance(band, series_style("td3").color), 40);
}

TEST(LineChart, ClipsDataToThePlotArea) {
  LineChart chart;
  chart.axes.y = {"Rate (%)", 0.0, 100.0, 5};
  chart.series.push_back({"apf", "", {0, 1, 2}, {50, 180, 50}, {}, {}, false});
  chart.legend = false;
  cv::Mat img = blank();
  Canvas canvas(img, 1.0);
  const Axes axes = draw_line_chart(canvas, {0, 0, 640, 480}, chart);
  const cv::Scalar color = series_style("apf").color;
  EXPECT_TRUE(color_near(img, axes.to_pixel(49.0 / 130.0, 99), color, 3));  // where it leaves
  const cv::Rect above(0, 0, img.cols, static_cast<int>(axes.area.y) - 2);
  EXPECT_EQ(count_color(img, above, color, 60), 0);
}

TEST(LineChart, LegendShowsEverySeries) {
  LineChart chart = sweep_chart();
  const cv::Mat with = render(Panel{chart});
  chart.legend = false;
  const cv::Mat without = render(Panel{chart});
  cv::Mat diff;
  cv::absdiff(with, without, diff);
  cv::Mat changed;
  cv::cvtColor(diff, changed, cv::COLOR_BGR2GRAY);
  const cv::Rect box = cv::boundingRect(changed > 0);
  ASSERT_GT(box.area(), 0);
  for (const auto& s : chart.series) EXPECT_GT(count_color(with, box, series_style(s.key).color, 20), 10) << s.key;
  EXPECT_GT(count_color(with, box, kInk, 60), 30);  // the labels
}

TEST(LineChart, RejectsMismatchedSeries) {
  LineChart chart;
  chart.series.push_back({"td3", "", {0, 1, 2}, {1, 2}, {}, {}, false});
  EXPECT_THROW(render(Panel{chart}), std::runtime_error);
}

// ---- bar chart --------------------------------------------------------------------------

BarChart metrics_chart() {
  BarChart chart;
  chart.axes.title = "ENV-I outcomes";
  chart.axes.x_categories = {"Success", "Collision", "Stray"};
  chart.axes.y = {"Rate (%)", 0.0, 100.0, 5};
  const double values[3][3] = {{93.6, 5.8, 0.6}, {35.8, 36.0, 28.2}, {55.8, 40.4, 3.8}};
  const char* keys[3] = {"sddpg", "ddpg", "td3"};
  for (int k = 0; k < 3; ++k) {
    BarSeries s{keys[k], "", {}, {}, {}};
    for (int m = 0; m < 3; ++m) {
      const Interval ci = wilson_interval(std::lround(values[k][m] * 10), 1000);
      s.values.push_back(values[k][m]);
      s.lo.push_back(100 * ci.lo);
      s.hi.push_back(100 * ci.hi);
    }
    chart.series.push_back(s);
  }
  return chart;
}

TEST(BarChart, BarsStandWhereTheirValuesAre) {
  const BarChart chart = metrics_chart();
  cv::Mat img = blank();
  Canvas canvas(img, 1.0);
  const Axes axes = draw_bar_chart(canvas, {0, 0, 640, 480}, chart);
  for (std::size_t k = 0; k < chart.series.size(); ++k) {
    const BarSeries& s = chart.series[k];
    const cv::Scalar color = series_style(s.key).color;
    for (std::size_t g = 0; g < s.values.size(); ++g) {
      const double x = bar_center(g, k, chart.series.size());
      if (s.values[g] > 3) {
        EXPECT_TRUE(color_near(img, axes.to_pixel(x, s.values[g] / 2), color, 0, 2)) << s.key << " " << g;
      }
      // Above the interval: no bar. On the interval's upper end: the error bar's ink.
      if (s.hi[g] < 85) {
        EXPECT_FALSE(color_near(img, axes.to_pixel(x, s.hi[g] + 8), color, 1, 20)) << s.key << " " << g;
      }
      EXPECT_TRUE(color_near(img, axes.to_pixel(x, s.hi[g]), kInk, 1, 60)) << s.key << " " << g;
    }
  }
}

TEST(BarChart, RejectsAValueCountThatIsNotTheCategoryCount) {
  BarChart chart = metrics_chart();
  chart.series[1].values.pop_back();
  EXPECT_THROW(render(Panel{chart}), std::runtime_error);
}

// ---- scene views ------------------------------------------------------------------------

TEST(TopView, ObstaclesPathsStartAndGoalAreToScale) {
  const json j = load_fixture("scene.json");
  TopView view{"Top view", scene_from(j), paths_from(j), true, true};
  cv::Mat img = blank();
  Canvas canvas(img, 1.0);
  const Axes axes = draw_top_view(canvas, {0, 0, 640, 480}, view);
  EXPECT_NEAR(axes.pixels_per_x(), axes.pixels_per_y(), 1e-9);  // equal aspect
  for (const auto& o : view.scene.obstacles) {
    EXPECT_TRUE(color_near(img, axes.to_pixel(o.x, o.y), obstacle_color(o.height, view.scene.ceiling), 0, 3));
    // Just outside the obstacle's reach (1.5 radius on the diagonal, where a square's corner
    // still is not): background.
    EXPECT_TRUE(all_background(img, axes.to_pixel(o.x + 1.6 * o.radius_or_half, o.y), 1));
  }
  for (const auto& p : view.paths) {
    const Point3& a = p.points[p.points.size() / 2 - 1];
    const Point3& b = p.points[p.points.size() / 2];
    EXPECT_TRUE(color_near(img, axes.to_pixel((a[0] + b[0]) / 2, (a[1] + b[1]) / 2), series_style(p.series).color))
        << p.series;
  }
  EXPECT_TRUE(color_near(img, axes.to_pixel(200, 200), kStartColor, 1, 20));
  EXPECT_TRUE(color_near(img, axes.to_pixel(1600, 1600), kGoalColor, 1, 20));
  EXPECT_TRUE(all_background(img, axes.to_pixel(1500, 300)));  // empty part of the world
  // The legend row under the map names the three algorithms (their colours appear below it).
  const cv::Rect below(0, static_cast<int>(axes.area.y + axes.area.height) + 30, img.cols, img.rows);
  for (const auto& p : view.paths) EXPECT_GT(count_color(img, below, series_style(p.series).color, 20), 10);
}

// A wall 1200 m long and 20 m thick across the map, turned by 30 degrees.
SceneView walled_scene() {
  SceneView s;
  s.ceiling = 300;
  s.obstacles.push_back({ObstacleShape::kWall, 900, 900, 600, 240, std::numbers::pi / 6, 10});
  return s;
}

TEST(TopView, AWallIsDrawnAlongItsLengthAndNoWider) {
  TopView view{"walls", walled_scene(), {}, false, true};
  cv::Mat img = blank();
  Canvas canvas(img, 1.0);
  const Axes axes = draw_top_view(canvas, {0, 0, 640, 480}, view);
  const ObstacleView& w = view.scene.obstacles[0];
  const double c = std::cos(w.yaw), s = std::sin(w.yaw);
  for (const double u : {-580.0, -300.0, 0.0, 300.0, 580.0}) {  // along the wall
    EXPECT_TRUE(color_near(img, axes.to_pixel(w.x + c * u, w.y + s * u), obstacle_color(w.height, 300), 0, 3)) << u;
    EXPECT_TRUE(all_background(img, axes.to_pixel(w.x + c * u - s * 40, w.y + s * u + c * 40), 1)) << u;  // 40 m beside it
  }
  EXPECT_TRUE(all_background(img, axes.to_pixel(w.x + c * 640, w.y + s * 640), 1));  // 40 m past its end
}

TEST(ObliqueView, AWallIsOneSolidPrismWithoutSeams) {
  ObliqueView view;
  view.scene = walled_scene();  // seen side on from the default azimuth: its long face fills a band
  view.legend = false;
  const cv::Mat img = render(Panel{view});
  // The longest run of dark pixels in any row lies across the face; inside it has one shade: the
  // cuts between the 40 m pieces the wall is painted in leave no outline across it.
  const auto dark = [&](int x, int y) { return distance(img.at<cv::Vec3b>(y, x), cv::Scalar(0, 0, 0)) < 140; };
  int row = 0, from = 0, longest = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0, run = 0; x < img.cols; ++x) {
      run = dark(x, y) ? run + 1 : 0;
      if (run > longest) longest = run, row = y, from = x - run + 1;
    }
  ASSERT_GT(longest, 200);  // the 1200 m face spans a third of the panel
  const cv::Vec3b middle = img.at<cv::Vec3b>(row, from + longest / 2);
  int off = 0;
  for (int x = from + 10; x < from + longest - 10; ++x)  // short of the corners at its two ends
    off += distance(img.at<cv::Vec3b>(row, x), cv::Scalar(middle[0], middle[1], middle[2])) > 2;
  EXPECT_EQ(off, 0) << "of " << longest << " face pixels in row " << row;
}

TEST(TopView, RejectsAWorldWithoutArea) {
  TopView view;
  view.scene.size_x = 0;
  EXPECT_THROW(render(Panel{view}), std::runtime_error);
}

TEST(ObliqueView, DrawsPrismsPathsAndEndpoints) {
  const json j = load_fixture("scene.json");
  ObliqueView view;
  view.title = "3-D view";
  view.scene = scene_from(j);
  view.paths = paths_from(j);
  const cv::Mat img = render(Panel{view});
  ASSERT_EQ(img.size(), cv::Size(640, 480));
  const cv::Rect all(0, 0, img.cols, img.rows);
  for (const auto& p : view.paths) EXPECT_GT(count_color(img, all, series_style(p.series).color, 20), 60) << p.series;
  EXPECT_GT(count_color(img, all, kStartColor, 20), 15);
  EXPECT_GT(count_color(img, all, kGoalColor, 20), 15);
  // The tallest obstacle's top face is drawn in its height shade.
  EXPECT_GT(count_color(img, all, obstacle_color(240, 300) * 1.04, 6), 100);
}

// ---- figures ----------------------------------------------------------------------------

PanelGrid four_panels() {
  const json j = load_fixture("scene.json");
  PanelGrid grid;
  grid.title = "Four panels";
  grid.panels = {sweep_chart(), metrics_chart(), TopView{"map", scene_from(j), paths_from(j), true, true},
                 ObliqueView{"3-D", scene_from(j), paths_from(j)}};
  return grid;
}

TEST(Figure, SizesFollowTheOptionsAndScaleTwoDoublesThem) {
  const LineChart chart = sweep_chart();
  EXPECT_EQ(render(Panel{chart}).size(), cv::Size(640, 480));
  EXPECT_EQ(render(Panel{chart}, {640, 480, 2.0}).size(), cv::Size(1280, 960));
  EXPECT_EQ(render(Panel{chart}, {400, 300, 3.0}).size(), cv::Size(1200, 900));
  const PanelGrid grid = four_panels();
  const cv::Size one = render(grid).size();
  EXPECT_EQ(one.width, 1280);
  EXPECT_GT(one.height, 960);  // + title and legend strips
  EXPECT_EQ(render(grid, {640, 480, 2.0}).size(), one * 2);
}

TEST(Figure, ScaledChartKeepsItsLayout) {
  // At scale 2 the same data lands at twice the pixel position (to a pixel or two of rounding).
  const LineChart chart = sweep_chart();
  cv::Mat a = blank(), b = blank(1280, 960);
  Canvas ca(a, 1.0), cb(b, 2.0);
  const Axes one = draw_line_chart(ca, {0, 0, 640, 480}, chart);
  const Axes two = draw_line_chart(cb, {0, 0, 1280, 960}, chart);
  EXPECT_NEAR(two.area.x, 2 * one.area.x, 4);
  EXPECT_NEAR(two.area.width, 2 * one.area.width, 4);
  EXPECT_NEAR(two.area.height, 2 * one.area.height, 4);
}

TEST(Figure, SmallChartsGetFewerTicksSoLabelsDoNotTouch) {
  LineChart chart;
  chart.axes.x.label = "Episode";
  chart.series.push_back({"td3", "", {1, 2000}, {-1200.5, 150.25}, {}, {}, false});
  chart.legend = false;
  cv::Mat img = blank(180, 120);
  Canvas canvas(img, 1.0);
  const Axes axes = draw_line_chart(canvas, {0, 0, 180, 120}, chart);
  int widest = 0;
  for (double v : axes.x_ticks.values) widest = std::max(widest, canvas.text_size(format_tick(v, axes.x_ticks.decimals), TextRole::kTick).width);
  EXPECT_GE(axes.x_ticks.step * axes.pixels_per_x(), widest);
  EXPECT_GE(axes.y_ticks.step * axes.pixels_per_y(), canvas.text_size("0", TextRole::kTick).height);
  EXPECT_LE(axes.x_ticks.lo, 1);
  EXPECT_GE(axes.x_ticks.hi, 2000);
}

TEST(Figure, PanelGridDrawsEveryPanelAndOneSharedLegend) {
  const PanelGrid grid = four_panels();
  const cv::Mat img = render(grid);
  const int title = 34;
  for (int i = 0; i < 4; ++i) {
    const cv::Rect panel((i % 2) * 640, title + (i / 2) * 480, 640, 480);
    EXPECT_GT(count_color(img, panel, kInk, 60), 500) << "panel " << i;  // axes and labels
    EXPECT_GT(count_color(img, panel, series_style("sddpg").color, 20), 20) << "panel " << i;
  }
  const cv::Rect strip(0, title + 960, img.cols, img.rows - title - 960);
  for (const char* key : {"sddpg", "ddpg", "td3"}) EXPECT_GT(count_color(img, strip, series_style(key).color, 20), 10) << key;
  EXPECT_GT(count_color(img, strip, kStartColor, 20), 5);
  EXPECT_THROW(render(PanelGrid{"", 1, 1, grid.panels, true}), std::runtime_error);
}

TEST(Figure, PngIsWrittenAtomicallyAndReadsBack) {
  const fs::path dir = fs::temp_directory_path() / ("sdnav_plot_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path png = dir / "fig.png";
  save_png(Panel{sweep_chart()}, png, {320, 240, 1.0});
  const cv::Mat back = cv::imread(png.string());
  EXPECT_EQ(back.size(), cv::Size(320, 240));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);  // no temporary left behind
  EXPECT_THROW(save_png(Panel{sweep_chart()}, dir / "missing" / "fig.png"), std::runtime_error);
  fs::remove_all(dir);
}

// ---- the paper's metric figures ---------------------------------------------

using testing_metrics::point;
using testing_metrics::two_algorithms;

TEST(PaperFigures, BarsAndLinesShowRatesInPercent) {
  const PanelGrid bars = metric_bars("Fig. 7", {"ENV-II", "ENV-III"}, two_algorithms());
  ASSERT_EQ(bars.panels.size(), 4u);
  const auto& success = std::get<BarChart>(bars.panels[0]);
  EXPECT_DOUBLE_EQ(success.series[0].values[0], 93.6);
  EXPECT_DOUBLE_EQ(success.series[1].hi[0], 100 * wilson_interval(358, 1000).hi);
  EXPECT_TRUE(std::isnan(std::get<BarChart>(bars.panels[3]).series[1].values[1]));  // no success: no bar
  const PanelGrid lines = metric_lines("Fig. 9", "Obstacle density x_d", {0.4, 0.8}, two_algorithms());
  EXPECT_DOUBLE_EQ(std::get<LineChart>(lines.panels[1]).series[1].y[1], 90.0);
  EXPECT_EQ(render(bars, {320, 240, 1.0}).cols, 640);
  EXPECT_EQ(render(lines, {320, 240, 1.0}).cols, 640);
}

TEST(PaperFigures, ConvergenceUsesTheEpisodesEverySeedReached) {
  const LineChart chart = convergence_chart("Fig. 5", {{"td3", {{0, 2, 4, 6}, {2, 4, 6}}}}, 1);
  ASSERT_EQ(chart.series.size(), 1u);
  EXPECT_EQ(chart.series[0].x, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(chart.series[0].y, (std::vector<double>{1, 3, 5}));
  EXPECT_THROW(convergence_chart("Fig. 5", {{"td3", {}}}, 1), std::runtime_error);
}

}  // namespace
}  // namespace sdnav::tools::plot
