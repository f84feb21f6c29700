#include "tools/plot/palette.h"

#include <algorithm>
#include <array>
#include <cstdint>

namespace sdnav::tools::plot {
namespace {

cv::Scalar from_rgb_hex(std::uint32_t rgb) {
  return cv::Scalar(rgb & 0xFF, (rgb >> 8) & 0xFF, (rgb >> 16) & 0xFF);
}

// Tableau-10 colours without its red and green (those mark start and goal).
const std::vector<SeriesStyle>& known_styles() {
  static const std::vector<SeriesStyle> styles = {
      {"sddpg", "SDDPG-NAV", from_rgb_hex(0x1F77B4)},  // blue
      {"ddpg", "DDPG", from_rgb_hex(0xFF7F0E)},        // orange
      {"td3", "TD3", from_rgb_hex(0x9467BD)},          // purple
      {"straight", "Straight", from_rgb_hex(0x8C564B)},  // brown
      {"apf", "APF", from_rgb_hex(0x17BECF)},          // cyan
  };
  return styles;
}

constexpr std::array<std::uint32_t, 4> kFallbackRgb = {0xE377C2, 0xBCBD22, 0x7F7F7F, 0x393B79};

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
  for (const auto& s : known_styles()) {
    if (s.key == key) return s;
  }
  const auto index = static_cast<std::size_t>(fnv1a(key) % kFallbackRgb.size());
  return {std::string(key), std::string(key), from_rgb_hex(kFallbackRgb[index])};
}

const std::vector<std::string>& known_series_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& s : known_styles()) k.push_back(s.key);
    return k;
  }();
  return keys;
}

std::vector<std::string> canonical_order(const std::vector<std::string>& keys) {
  std::vector<std::string> out;
  for (const auto& known : known_series_keys()) {
    if (std::find(keys.begin(), keys.end(), known) != keys.end()) out.push_back(known);
  }
  for (const auto& k : keys) {
    if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  }
  return out;
}

cv::Scalar obstacle_color(double height, double ceiling) {
  const double t = ceiling > 0.0 ? std::clamp(height / ceiling, 0.0, 1.0) : 0.5;
  const cv::Scalar low(222, 220, 216);  // BGR light warm grey
  const cv::Scalar high(92, 80, 70);    // BGR dark slate
  return low * (1.0 - t) + high * t;
}

}  // namespace sdnav::tools::plot
