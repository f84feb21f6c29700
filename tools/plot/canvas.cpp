#include "tools/plot/canvas.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <utility>

namespace sdnav::tools::plot {
namespace {

// OpenCV draws with sub-pixel precision when points are given in fixed point with this shift.
constexpr int kShift = 4;
constexpr double kOne = 1 << kShift;

// Length of the UTF-8 sequence that starts with byte c (1 for ASCII and stray bytes).
std::size_t utf8_length(unsigned char c) {
  if (c >= 0xF0) return 4;
  if (c >= 0xE0) return 3;
  if (c >= 0xC0) return 2;
  return 1;
}

}  // namespace

std::string hershey_safe(std::string_view text) {
  static const std::pair<std::string_view, std::string_view> kReplacements[] = {
      {"\u00B1", "+/-"}, {"\u00D7", "x"}, {"\u2013", "-"}, {"\u2014", "-"}, {"\u2212", "-"},
      {"\u00B0", " deg"}, {"\u03BC", "u"}, {"\u00B5", "u"}, {"\u2248", "~"}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    const std::size_t n = std::min(utf8_length(c), text.size() - i);
    const std::string_view seq = text.substr(i, n);
    std::string_view replacement = "?";
    for (const auto& [from, to] : kReplacements) {
      if (seq == from) replacement = to;
    }
    out += replacement;
    i += n;
  }
  return out;
}

Canvas::Canvas(cv::Mat image, double scale) : image_(image), scale_(scale), origin_(0, 0) {
  if (image.type() != CV_8UC3) throw std::runtime_error("Canvas: the image must be 8-bit BGR");
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw std::runtime_error("Canvas: scale must be positive, got " + std::to_string(scale));
  }
}

int Canvas::px(double base) const { return std::max(1, static_cast<int>(std::lround(base * scale_))); }

Canvas Canvas::clipped(cv::Rect rect) const {
  const cv::Rect inside = rect & bounds();
  return Canvas(image_(inside - origin_), scale_, inside.tl());
}

cv::Point Canvas::fixed(cv::Point2d p) const {
  return {static_cast<int>(std::lround((p.x - origin_.x) * kOne)),
          static_cast<int>(std::lround((p.y - origin_.y) * kOne))};
}

double Canvas::font_scale(TextRole role) const {
  switch (role) {
    case TextRole::kTick: return 0.42 * scale_;
    case TextRole::kLabel: return 0.48 * scale_;
    case TextRole::kLegend: return 0.44 * scale_;
    case TextRole::kTitle: return 0.5 * scale_;
    case TextRole::kFigureTitle: return 0.6 * scale_;
    case TextRole::kNote: return 0.38 * scale_;
  }
  return 0.45 * scale_;
}

int Canvas::font_face(TextRole role) const {
  // Duplex (double stroke) for titles reads as bold next to the simplex body text.
  return role == TextRole::kTitle || role == TextRole::kFigureTitle ? cv::FONT_HERSHEY_DUPLEX
                                                                    : cv::FONT_HERSHEY_SIMPLEX;
}

int Canvas::font_thickness(TextRole) const { return std::max(1, static_cast<int>(std::lround(scale_))); }

cv::Size Canvas::text_size(std::string_view text, TextRole role) const {
  int baseline = 0;
  const cv::Size s = cv::getTextSize(hershey_safe(text), font_face(role), font_scale(role),
                                     font_thickness(role), &baseline);
  return {s.width, s.height + baseline};
}

void Canvas::text(std::string_view text, cv::Point2d anchor, TextRole role, HAlign h, VAlign v,
                  const cv::Scalar& color) {
  int baseline = 0;
  const std::string s = hershey_safe(text);
  const cv::Size size = cv::getTextSize(s, font_face(role), font_scale(role), font_thickness(role),
                                        &baseline);
  double x = anchor.x;
  if (h == HAlign::kCenter) x -= size.width / 2.0;
  if (h == HAlign::kRight) x -= size.width;
  const double box = size.height + baseline;
  double top = anchor.y;
  if (v == VAlign::kMiddle) top -= box / 2.0;
  if (v == VAlign::kBottom) top -= box;
  const cv::Point org(static_cast<int>(std::lround(x)) - origin_.x,
                      static_cast<int>(std::lround(top + size.height)) - origin_.y);
  cv::putText(image_, s, org, font_face(role), font_scale(role), color, font_thickness(role),
              cv::LINE_AA);
}

void Canvas::text_vertical(std::string_view text, cv::Point2d center, TextRole role,
                           const cv::Scalar& color) {
  // putText cannot rotate: draw the text as a coverage mask, turn the mask, blend the colour.
  int baseline = 0;
  const std::string s = hershey_safe(text);
  const cv::Size size = cv::getTextSize(s, font_face(role), font_scale(role), font_thickness(role),
                                        &baseline);
  const int pad = 2 + font_thickness(role);
  cv::Mat mask = cv::Mat::zeros(size.height + baseline + 2 * pad, size.width + 2 * pad, CV_8U);
  cv::putText(mask, s, cv::Point(pad, pad + size.height), font_face(role), font_scale(role),
              cv::Scalar(255), font_thickness(role), cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(mask, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Point tl(static_cast<int>(std::lround(center.x - turned.cols / 2.0)),
                     static_cast<int>(std::lround(center.y - turned.rows / 2.0)));
  const cv::Rect target = cv::Rect(tl, turned.size()) & bounds();
  for (int y = target.y; y < target.y + target.height; ++y) {
    for (int x = target.x; x < target.x + target.width; ++x) {
      const double a = turned.at<std::uint8_t>(y - tl.y, x - tl.x) / 255.0;
      if (a <= 0.0) continue;
      auto& p = image_.at<cv::Vec3b>(y - origin_.y, x - origin_.x);
      for (int c = 0; c < 3; ++c) p[c] = cv::saturate_cast<std::uint8_t>(p[c] * (1 - a) + color[c] * a);
    }
  }
}

// One polygon (OpenCV's list of polygons of one) in this view's fixed point.
std::vector<std::vector<cv::Point>> Canvas::fixed_polygon(const std::vector<cv::Point2d>& points) const {
  std::vector<std::vector<cv::Point>> polygons(1);
  polygons[0].reserve(points.size());
  for (const auto& p : points) polygons[0].push_back(fixed(p));
  return polygons;
}

void Canvas::line(cv::Point2d a, cv::Point2d b, const cv::Scalar& color, double base_thickness) {
  cv::line(image_, fixed(a), fixed(b), color, px(base_thickness), cv::LINE_AA, kShift);
}

void Canvas::polyline(const std::vector<cv::Point2d>& points, const cv::Scalar& color,
                      double base_thickness, bool closed) {
  if (points.size() < 2) return;
  cv::polylines(image_, fixed_polygon(points), closed, color, px(base_thickness), cv::LINE_AA, kShift);
}

void Canvas::fill_polygon(const std::vector<cv::Point2d>& points, const cv::Scalar& color,
                          double alpha, bool antialias) {
  if (points.size() < 3) return;
  const std::vector<std::vector<cv::Point>> polys = fixed_polygon(points);
  const int line_type = antialias ? cv::LINE_AA : cv::LINE_8;
  if (alpha >= 1.0) {
    cv::fillPoly(image_, polys, color, line_type, kShift);
    return;
  }
  cv::Mat overlay = image_.clone();
  cv::fillPoly(overlay, polys, color, line_type, kShift);
  cv::addWeighted(overlay, alpha, image_, 1.0 - alpha, 0.0, image_);
}

void Canvas::fill_rect(cv::Rect2d rect, const cv::Scalar& color) {
  fill_polygon({rect.tl(), {rect.x + rect.width, rect.y}, rect.br(), {rect.x, rect.y + rect.height}},
               color);
}

void Canvas::stroke_rect(cv::Rect2d rect, const cv::Scalar& color, double base_thickness) {
  polyline({rect.tl(), {rect.x + rect.width, rect.y}, rect.br(), {rect.x, rect.y + rect.height}},
           color, base_thickness, true);
}

void Canvas::disc(cv::Point2d center, double base_radius, const cv::Scalar& fill,
                  std::optional<cv::Scalar> outline) {
  const int r = static_cast<int>(std::lround(base_radius * scale_ * kOne));
  cv::circle(image_, fixed(center), r, fill, cv::FILLED, cv::LINE_AA, kShift);
  if (outline) cv::circle(image_, fixed(center), r, *outline, px(1.0), cv::LINE_AA, kShift);
}

void Canvas::circle_px(cv::Point2d center, double radius_px, const cv::Scalar& color,
                       double base_thickness) {
  cv::circle(image_, fixed(center), static_cast<int>(std::lround(radius_px * kOne)), color,
             px(base_thickness), cv::LINE_AA, kShift);
}

void Canvas::fill_circle_px(cv::Point2d center, double radius_px, const cv::Scalar& color) {
  cv::circle(image_, fixed(center), static_cast<int>(std::lround(radius_px * kOne)), color,
             cv::FILLED, cv::LINE_AA, kShift);
}

void Canvas::cross(cv::Point2d c, double base_half, const cv::Scalar& color, double base_thickness) {
  const double h = pxd(base_half);
  line({c.x - h, c.y - h}, {c.x + h, c.y + h}, color, base_thickness);
  line({c.x - h, c.y + h}, {c.x + h, c.y - h}, color, base_thickness);
}

}  // namespace sdnav::tools::plot
