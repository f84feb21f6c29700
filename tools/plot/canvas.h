// A thin drawing layer over a cv::Mat: every size is given at scale 1 and multiplied by the
// canvas scale, text is Hershey with anti-aliasing, and a canvas can be narrowed to a clip
// rectangle while callers keep using the coordinates of the whole image.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sdnav::tools::plot {

enum class TextRole { kTick, kLabel, kLegend, kTitle, kFigureTitle, kNote };
enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kTop, kMiddle, kBottom };  // of the text's box, descenders included

// Hershey fonts cover printable ASCII only: common symbols become ASCII ("±" -> "+/-",
// "×" -> "x", dashes -> "-", "°" -> " deg", "μ" -> "u"), anything else outside ASCII -> "?".
std::string hershey_safe(std::string_view text);

class Canvas {
 public:
  // Draws into `image` (8-bit BGR); `scale` multiplies every size (1 = screen, 2-3 = print).
  Canvas(cv::Mat image, double scale);

  double scale() const { return scale_; }
  // A length given at scale 1, in pixels of this canvas (at least 1).
  int px(double base) const;
  double pxd(double base) const { return base * scale_; }

  // The full image rectangle, in image coordinates.
  cv::Rect bounds() const { return {origin_, cv::Size(image_.cols, image_.rows)}; }
  // The same image, drawing clipped to `rect` (image coordinates stay those of the whole image).
  Canvas clipped(cv::Rect rect) const;

  // Size of a text box: width, and height from the cap line to the lowest descender.
  cv::Size text_size(std::string_view text, TextRole role) const;
  void text(std::string_view text, cv::Point2d anchor, TextRole role, HAlign h, VAlign v,
            const cv::Scalar& color);
  // Text turned 90° counter-clockwise (reads bottom to top), centred on `center`.
  void text_vertical(std::string_view text, cv::Point2d center, TextRole role,
                     const cv::Scalar& color);

  void line(cv::Point2d a, cv::Point2d b, const cv::Scalar& color, double base_thickness);
  void polyline(const std::vector<cv::Point2d>& points, const cv::Scalar& color,
                double base_thickness, bool closed = false);
  // Filled polygon, blended over what is there with opacity `alpha` in (0, 1].
  // antialias=false leaves no seams between adjacent faces of one solid (the 3-D view).
  void fill_polygon(const std::vector<cv::Point2d>& points, const cv::Scalar& color,
                    double alpha = 1.0, bool antialias = true);
  void fill_rect(cv::Rect2d rect, const cv::Scalar& color);
  void stroke_rect(cv::Rect2d rect, const cv::Scalar& color, double base_thickness);
  // A disc of radius `base_radius` (scaled), optionally outlined.
  void disc(cv::Point2d center, double base_radius, const cv::Scalar& fill,
            std::optional<cv::Scalar> outline = std::nullopt);
  // A circle outline with a radius in pixels (not scaled): used for obstacles drawn to scale.
  void circle_px(cv::Point2d center, double radius_px, const cv::Scalar& color,
                 double base_thickness);
  void fill_circle_px(cv::Point2d center, double radius_px, const cv::Scalar& color);
  void cross(cv::Point2d center, double base_half, const cv::Scalar& color, double base_thickness);

 private:
  Canvas(cv::Mat image, double scale, cv::Point origin) : image_(image), scale_(scale), origin_(origin) {}
  cv::Point fixed(cv::Point2d p) const;  // image coords -> sub-pixel fixed point of this view
  std::vector<std::vector<cv::Point>> fixed_polygon(const std::vector<cv::Point2d>& points) const;
  double font_scale(TextRole role) const;
  int font_face(TextRole role) const;
  int font_thickness(TextRole role) const;

  cv::Mat image_;  // a view: the whole image, or a clip rectangle of it
  double scale_;
  cv::Point origin_;  // image coordinates of image_(0, 0)
};

}  // namespace sdnav::tools::plot
