#include "tools/plot/oblique_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "tools/plot/legend.h"
#include "tools/plot/palette.h"
#include "tools/plot/scene_marks.h"
#include "tools/plot/ticks.h"

namespace sdnav::tools::plot {
namespace {

constexpr double kPad = 8.0;
constexpr double kGap = 6.0;
constexpr int kCircleSegments = 36;
constexpr double kPathWidth = 2.0;
const cv::Scalar kGround(246, 246, 246);
const cv::Scalar kWire(200, 200, 200);

struct Vec3 {
  double x, y, z;
};

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Orthographic camera: world metres -> image pixels, with a depth for painter's ordering.
class Projection {
 public:
  Projection(const ObliqueView& v) : z_scale_(v.z_scale) {
    const double az = v.azimuth_deg * std::numbers::pi / 180.0;
    const double el = v.elevation_deg * std::numbers::pi / 180.0;
    toward_viewer_ = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    right_ = {-std::sin(az), std::cos(az), 0.0};
    up_ = {-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)};
    centre_ = {v.scene.x_min + v.scene.size_x / 2, v.scene.y_min + v.scene.size_y / 2, 0.0};
  }
  // Unscaled screen coordinates (u right, v up), metres.
  cv::Point2d screen(double x, double y, double z) const {
    const Vec3 p{x - centre_.x, y - centre_.y, z * z_scale_};
    return {dot(p, right_), dot(p, up_)};
  }
  double depth(double x, double y, double z) const {
    return dot({x - centre_.x, y - centre_.y, z * z_scale_}, toward_viewer_);
  }
  // Fits the screen box [lo, hi] into `area`, preserving the aspect ratio.
  void fit(cv::Point2d lo, cv::Point2d hi, cv::Rect2d area) {
    pixels_per_m_ = std::min(area.width / (hi.x - lo.x), area.height / (hi.y - lo.y));
    offset_ = {area.x + (area.width - (hi.x - lo.x) * pixels_per_m_) / 2 - lo.x * pixels_per_m_,
               area.y + (area.height - (hi.y - lo.y) * pixels_per_m_) / 2 + hi.y * pixels_per_m_};
  }
  cv::Point2d px(double x, double y, double z) const {
    const cv::Point2d s = screen(x, y, z);
    return {offset_.x + s.x * pixels_per_m_, offset_.y - s.y * pixels_per_m_};
  }
  const Vec3& toward_viewer() const { return toward_viewer_; }
  void shift_down(double pixels) { offset_.y += pixels; }

 private:
  double z_scale_;
  Vec3 toward_viewer_{}, right_{}, up_{}, centre_{};
  double pixels_per_m_ = 1.0;
  cv::Point2d offset_;
};

// One prism the view paints: a footprint ring (counter-clockwise) standing `height` high. A wall is
// painted as short pieces, so that the back-to-front order by centre holds along its length; the
// cuts between pieces are no sides of the wall, so they are neither filled nor outlined.
struct Prism {
  std::vector<std::array<double, 2>> ring;
  std::vector<bool> side;  // ring edge i (ring[i] -> ring[i + 1]) is a side of the obstacle
  double height = 0.0;
  double x = 0.0, y = 0.0;  // centre, for the painting order
  bool round = false;       // a cylinder's ring: vertical outlines at the silhouette only
};

// m: a wall is cut into pieces at most this long (or twice its thickness, if that is more).
constexpr double kWallPiece = 40.0;

std::vector<Prism> prisms_of(const ObstacleView& o) {
  if (o.shape == ObstacleShape::kCircle) {
    Prism p{{}, std::vector<bool>(kCircleSegments, true), o.height, o.x, o.y, true};
    for (int i = 0; i < kCircleSegments; ++i) {
      const double a = 2 * std::numbers::pi * i / kCircleSegments;
      p.ring.push_back({o.x + o.radius_or_half * std::cos(a), o.y + o.radius_or_half * std::sin(a)});
    }
    return {p};
  }
  if (o.shape == ObstacleShape::kBox) {
    const auto corners = box_corners(o);
    return {Prism{{corners.begin(), corners.end()}, std::vector<bool>(4, true), o.height, o.x, o.y, false}};
  }
  const double length = 2 * o.radius_or_half;
  const int pieces = std::max(1, static_cast<int>(std::ceil(length / std::max(kWallPiece, 4 * o.half_width))));
  const double c = std::cos(o.yaw), s = std::sin(o.yaw);
  std::vector<Prism> out;
  for (int k = 0; k < pieces; ++k) {
    const double u = -o.radius_or_half + (k + 0.5) * length / pieces;  // the piece's centre along the wall
    ObstacleView piece = o;
    piece.x = o.x + c * u;
    piece.y = o.y + s * u;
    piece.radius_or_half = length / pieces / 2;
    const auto corners = box_corners(piece);  // edges: long side, +x cut or end, long side, -x cut or end
    out.push_back({{corners.begin(), corners.end()}, {true, k == pieces - 1, true, k == 0}, o.height, piece.x, piece.y, false});
  }
  return out;
}

// Side faces that face the viewer, then the top; flat shading from a fixed light direction.
void draw_prism(Canvas& c, const Projection& pr, const Prism& p, double ceiling) {
  const auto& ring = p.ring;
  const cv::Scalar base = obstacle_color(p.height, ceiling);
  const Vec3 light{-0.5, -0.7, 0.5};
  const Vec3& view = pr.toward_viewer();
  const std::size_t n = ring.size();
  std::vector<bool> visible(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = ring[i];
    const auto& b = ring[(i + 1) % n];
    // Outward normal of a counter-clockwise ring edge.
    const Vec3 normal{b[1] - a[1], a[0] - b[0], 0.0};
    visible[i] = p.side[i] && dot(normal, view) > 0.0;
    if (!visible[i]) continue;
    const double len = std::hypot(normal.x, normal.y);
    const double lambert = std::max(0.0, dot(normal, light) / len / std::sqrt(dot(light, light)));
    const cv::Scalar shade = base * (0.62 + 0.33 * lambert);
    c.fill_polygon({pr.px(a[0], a[1], 0), pr.px(b[0], b[1], 0), pr.px(b[0], b[1], p.height),
                    pr.px(a[0], a[1], p.height)},
                   shade, 1.0, false);
  }
  std::vector<cv::Point2d> top;
  for (const auto& q : ring) top.push_back(pr.px(q[0], q[1], p.height));
  c.fill_polygon(top, base * 1.04, 1.0, false);
  // Anti-aliased outline: the top rim and the vertical edges at corners and silhouettes.
  const cv::Scalar edge = base * 0.55;
  if (std::all_of(p.side.begin(), p.side.end(), [](bool b) { return b; })) {
    c.polyline(top, edge, 1.0, true);
  } else {
    for (std::size_t i = 0; i < n; ++i)
      if (p.side[i]) c.line(top[i], top[(i + 1) % n], edge, 1.0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t before = (i + n - 1) % n;
    const bool outline = p.round ? visible[i] != visible[before]
                                 : p.side[i] && p.side[before] && (visible[i] || visible[before]);
    if (outline) c.line(pr.px(ring[i][0], ring[i][1], 0), pr.px(ring[i][0], ring[i][1], p.height), edge, 1.0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (visible[i]) {
      const auto& a = ring[i];
      const auto& b = ring[(i + 1) % n];
      c.line(pr.px(a[0], a[1], 0), pr.px(b[0], b[1], 0), edge, 1.0);
    }
  }
}

struct Box {
  double x0, x1, y0, y1, z1;
};

// As many ticks as fit along a projected edge with room for their labels (at most `most`).
int ticks_along(cv::Point2d a, cv::Point2d b, double label_px, int most) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  return std::clamp(static_cast<int>(length / (2.2 * label_px)), 2, most);
}

void draw_ground_and_axes(Canvas& c, const Projection& pr, const Box& b) {
  c.fill_polygon({pr.px(b.x0, b.y0, 0), pr.px(b.x1, b.y0, 0), pr.px(b.x1, b.y1, 0), pr.px(b.x0, b.y1, 0)}, kGround);
  const double label_w = c.text_size("0000", TextRole::kTick).width;
  const Ticks tx = ticks_within(b.x0, b.x1, ticks_along(pr.px(b.x0, b.y0, 0), pr.px(b.x1, b.y0, 0), label_w, 5));
  const Ticks ty = ticks_within(b.y0, b.y1, ticks_along(pr.px(b.x1, b.y0, 0), pr.px(b.x1, b.y1, 0), label_w, 5));
  for (double x : tx.values) c.line(pr.px(x, b.y0, 0), pr.px(x, b.y1, 0), kGridColor, 1.0);
  for (double y : ty.values) c.line(pr.px(b.x0, y, 0), pr.px(b.x1, y, 0), kGridColor, 1.0);
  // The airspace's wire box (its far edges; the near ones would cross the obstacles).
  c.line(pr.px(b.x0, b.y1, 0), pr.px(b.x0, b.y1, b.z1), kWire, 1.0);
  c.line(pr.px(b.x1, b.y1, 0), pr.px(b.x1, b.y1, b.z1), kWire, 1.0);
  c.line(pr.px(b.x0, b.y1, b.z1), pr.px(b.x1, b.y1, b.z1), kWire, 1.0);
  c.line(pr.px(b.x0, b.y0, b.z1), pr.px(b.x0, b.y1, b.z1), kWire, 1.0);
  c.polyline({pr.px(b.x0, b.y0, 0), pr.px(b.x1, b.y0, 0), pr.px(b.x1, b.y1, 0), pr.px(b.x0, b.y1, 0)}, kInk, 1.0, true);

  // Tick labels along the two front edges, and a z axis on the left vertical edge.
  const double gap = c.pxd(kGap);
  for (double x : tx.values) {
    const cv::Point2d p = pr.px(x, b.y0, 0);
    c.line(p, {p.x, p.y + gap * 0.7}, kInk, 1.0);
    c.text(format_tick(x, tx.decimals), {p.x, p.y + gap}, TextRole::kTick, HAlign::kCenter, VAlign::kTop, kInk);
  }
  for (double y : ty.values) {
    const cv::Point2d p = pr.px(b.x1, y, 0);
    c.line(p, {p.x + gap * 0.7, p.y}, kInk, 1.0);
    c.text(format_tick(y, ty.decimals), {p.x + gap, p.y}, TextRole::kTick, HAlign::kLeft, VAlign::kMiddle, kInk);
  }
  const double label_h = c.text_size("0", TextRole::kTick).height;
  const Ticks tz = ticks_within(0.0, b.z1, ticks_along(pr.px(b.x0, b.y0, 0), pr.px(b.x0, b.y0, b.z1), label_h * 1.4, 3));
  c.line(pr.px(b.x0, b.y0, 0), pr.px(b.x0, b.y0, b.z1), kInk, 1.0);
  for (double z : tz.values) {
    const cv::Point2d p = pr.px(b.x0, b.y0, z);
    c.line({p.x - gap * 0.7, p.y}, p, kInk, 1.0);
    c.text(format_tick(z, tz.decimals), {p.x - gap, p.y}, TextRole::kTick, HAlign::kRight, VAlign::kMiddle, kInk);
  }
  const cv::Point2d xm = pr.px((b.x0 + b.x1) / 2, b.y0, 0);
  const int tick_h = c.text_size("0", TextRole::kTick).height;
  c.text("x (m)", {xm.x - c.pxd(20), xm.y + 2 * gap + tick_h}, TextRole::kLabel, HAlign::kRight, VAlign::kTop, kInk);
  const cv::Point2d ym = pr.px(b.x1, (b.y0 + b.y1) / 2, 0);
  c.text("y (m)", {ym.x + c.pxd(42), ym.y + gap}, TextRole::kLabel, HAlign::kLeft, VAlign::kTop, kInk);
  const cv::Point2d zt = pr.px(b.x0, b.y0, b.z1);
  c.text("z (m)", {zt.x, zt.y - tick_h / 2.0 - gap}, TextRole::kLabel, HAlign::kCenter, VAlign::kBottom, kInk);
}

// Lowest pixel row of the drawing with its bottom tick labels.
double drawing_bottom(const Canvas& c, const Projection& pr, const Box& b) {
  double y = -1e300;
  for (double x : {b.x0, b.x1}) {
    for (double yy : {b.y0, b.y1}) y = std::max(y, pr.px(x, yy, 0).y);
  }
  return y + c.text_size("0", TextRole::kTick).height + c.pxd(3 * kGap);
}

// Highest pixel row of the drawing with the z axis title above it.
double drawing_top(const Canvas& c, const Projection& pr, const Box& b) {
  double y = 1e300;
  for (double x : {b.x0, b.x1}) {
    for (double yy : {b.y0, b.y1}) y = std::min(y, pr.px(x, yy, b.z1).y);
  }
  return y - c.text_size("0", TextRole::kTick).height / 2.0 - c.text_size("z (m)", TextRole::kLabel).height -
         c.pxd(kGap);
}

// The fit is limited by the panel's width; spread the spare height evenly above the drawing and
// below its legend instead of leaving it all at the bottom.
void center_vertically(const Canvas& c, Projection& pr, const Box& b, cv::Rect region, const std::string& title,
                       int legend_height) {
  double space_top = region.y + c.pxd(kPad);
  if (!title.empty()) space_top += c.text_size(title, TextRole::kTitle).height + c.pxd(2 * kGap);
  const double space_bottom = region.y + region.height - c.pxd(kPad);
  const double top = drawing_top(c, pr, b);
  const double bottom = drawing_bottom(c, pr, b) + legend_height;
  const double dy = std::max(space_top - top, ((space_top + space_bottom) - (top + bottom)) / 2);
  pr.shift_down(dy);
}

// The part of `region` the projected box may fill: room for the title above, the legend
// (`legend_height`, 0 for none) below, and tick labels around the box.
cv::Rect2d drawing_area(const Canvas& c, cv::Rect region, const std::string& title, int legend_height) {
  const double pad = c.pxd(kPad);
  double top = pad;
  if (!title.empty()) top += c.text_size(title, TextRole::kTitle).height + c.pxd(2 * kGap);
  top += c.text_size("z (m)", TextRole::kLabel).height + c.pxd(kGap);
  double bottom = pad + 2 * c.text_size("0", TextRole::kTick).height + c.text_size("x (m)", TextRole::kLabel).height + c.pxd(3 * kGap);
  if (legend_height > 0) bottom += legend_height + c.pxd(kGap);
  // The z tick labels hang left of the box, the y tick labels and the y title right of it.
  const double left = pad + c.text_size("000", TextRole::kTick).width + c.pxd(2 * kGap);
  const double right = pad + c.text_size("0000", TextRole::kTick).width + c.pxd(2 * kGap) +
                       c.text_size("y (m)", TextRole::kLabel).width;
  const cv::Rect2d area(region.x + left, region.y + top, region.width - left - right, region.height - top - bottom);
  if (area.width < 20 || area.height < 20) {
    throw std::runtime_error("oblique view: the panel is too small (" + std::to_string(region.width) + "x" +
                             std::to_string(region.height) + " px)");
  }
  return area;
}

// Scales and places the projection so that the box's eight corners fill `area`.
void fit_box(Projection& pr, const Box& box, const cv::Rect2d& area) {
  cv::Point2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (double x : {box.x0, box.x1}) {
    for (double y : {box.y0, box.y1}) {
      for (double z : {0.0, box.z1}) {
        const cv::Point2d p = pr.screen(x, y, z);
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
      }
    }
  }
  pr.fit(lo, hi, area);
}

// The paths' shadows, the obstacles far to near, then the paths in the air with their markers.
void draw_obstacles_and_paths(Canvas& c, const Projection& pr, const ObliqueView& view, const Box& box) {
  const SceneView& s = view.scene;
  // Shadows on the ground first, so obstacles hide them as they would hide the real path.
  for (const auto& p : view.paths) {
    std::vector<cv::Point2d> shadow;
    for (const auto& q : p.points) shadow.push_back(pr.px(q[0], q[1], 0));
    c.polyline(shadow, series_style(p.series).color * 0.35 + cv::Scalar(255, 255, 255) * 0.65, 1.0);
  }
  std::vector<Prism> prisms;
  for (const auto& o : s.obstacles)
    for (Prism& p : prisms_of(o)) prisms.push_back(std::move(p));
  std::stable_sort(prisms.begin(), prisms.end(),
                   [&](const Prism& a, const Prism& b) { return pr.depth(a.x, a.y, 0) < pr.depth(b.x, b.y, 0); });
  for (const Prism& p : prisms) draw_prism(c, pr, p, box.z1);

  // The paths in the air, drawn over the obstacles (an orthographic view has no better cue).
  const auto start = start_of(s, view.paths);
  for (const auto* end : {&start, &s.goal}) {
    if (*end) c.line(pr.px((**end)[0], (**end)[1], 0), pr.px((**end)[0], (**end)[1], (**end)[2]), kInk, 1.0);
  }
  for (const auto& p : view.paths) {
    std::vector<cv::Point2d> air;
    for (const auto& q : p.points) air.push_back(pr.px(q[0], q[1], q[2]));
    c.polyline(air, series_style(p.series).color, kPathWidth);
  }
  if (start) draw_start(c, pr.px((*start)[0], (*start)[1], (*start)[2]));
  if (s.goal) draw_goal(c, pr.px((*s.goal)[0], (*s.goal)[1], (*s.goal)[2]));
  for (const auto& p : view.paths) {
    if (!p.points.empty()) draw_outcome(c, pr.px(p.points.back()[0], p.points.back()[1], p.points.back()[2]), p);
  }
}

}  // namespace

void draw_oblique_view(Canvas& c, cv::Rect region, const ObliqueView& view) {
  const SceneView& s = view.scene;
  validate(s, view.paths);
  if (!(view.z_scale > 0.0) || !(view.elevation_deg > 0.0 && view.elevation_deg < 90.0)) {
    throw std::runtime_error("oblique view: z_scale must be positive and elevation in (0, 90) degrees, got " +
                             std::to_string(view.z_scale) + " and " + std::to_string(view.elevation_deg));
  }
  const Box box{s.x_min, s.x_min + s.size_x, s.y_min, s.y_min + s.size_y, s.ceiling > 0 ? s.ceiling : 1.0};
  const std::vector<LegendEntry> legend = view.legend ? scene_legend(s, view.paths) : std::vector<LegendEntry>{};
  const cv::Size legend_box = legend_size(c, legend, LegendLayout::kRow);
  const int legend_height = legend.empty() ? 0 : legend_box.height;

  Projection pr(view);
  fit_box(pr, box, drawing_area(c, region, view.title, legend_height));
  center_vertically(c, pr, box, region, view.title, legend_height);
  draw_ground_and_axes(c, pr, box);
  draw_obstacles_and_paths(c, pr, view, box);

  if (!view.title.empty()) {
    c.text(view.title, {region.x + region.width / 2.0, region.y + c.pxd(kPad)}, TextRole::kTitle, HAlign::kCenter,
           VAlign::kTop, kInk);
  }
  if (!legend.empty()) {
    // Right under the drawing and its axis labels rather than at the bottom of the panel.
    const double below = drawing_bottom(c, pr, box);
    const int y = static_cast<int>(std::min<double>(below, region.y + region.height - legend_box.height));
    const cv::Point tl(static_cast<int>(std::max<double>(region.x, region.x + (region.width - legend_box.width) / 2.0)), y);
    draw_legend(c, legend, tl, LegendLayout::kRow);
  }
}

}  // namespace sdnav::tools::plot
