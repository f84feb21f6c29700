#include "tools/plot/palette.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>

namespace sdnav::tools::plot {
namespace {

cv::Scalar from_rgb_hex(std::uint32_t rgb) {
  return cv::Scalar(rgb & 0xFF, (rgb >> 8) & 0xFF, (rgb >> 16) & 0xFF);
}

constexpr std::array<std::uint32_t, 4> kFallbackRgb = {0xBCBD22, 0x7F7F7F, 0x393B79, 0xAEC7E8};

std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

SeriesStyle series_style(std::string_view key) {
  const KnownSeries* known = find_series(key);
  const cv::Scalar color = from_rgb_hex(known ? known->rgb
                                              : kFallbackRgb[static_cast<std::size_t>(fnv1a(key) % kFallbackRgb.size())]);
  return {std::string(key), display_name(key), color};
}

cv::Scalar obstacle_color(double height, double ceiling) {
  const double t = ceiling > 0.0 ? std::clamp(height / ceiling, 0.0, 1.0) : 0.5;
  const cv::Scalar low(222, 220, 216);  // BGR light warm grey
  const cv::Scalar high(92, 80, 70);    // BGR dark slate
  return low * (1.0 - t) + high * t;
}

}  // namespace sdnav::tools::plot
