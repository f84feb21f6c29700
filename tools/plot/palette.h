// One colour per series key, the known ones' from tools/results/series.h, the same in every figure.
//
// Red and green are reserved for the start and goal markers of the scene views, so no
// series uses them. An unknown key gets a fallback colour chosen by a portable hash of the key,
// so it too keeps its colour from figure to figure.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "tools/results/series.h"

namespace sdnav::tools::plot {

struct SeriesStyle {
  std::string key;
  std::string display_name;  // tools::display_name(key)
  cv::Scalar color;          // BGR, as OpenCV draws
};

// The style of a series key; unknown keys get a fallback colour and their key as name.
SeriesStyle series_style(std::string_view key);

// Fixed colours of the scene views.
inline const cv::Scalar kStartColor{40, 40, 220};   // red
inline const cv::Scalar kGoalColor{60, 170, 40};    // green
inline const cv::Scalar kInk{30, 30, 30};           // text, axes
inline const cv::Scalar kGridColor{225, 225, 225};
inline const cv::Scalar kBackground{255, 255, 255};

// Obstacle fill for a height in [0, ceiling]: light grey (low) to dark slate (tall).
cv::Scalar obstacle_color(double height, double ceiling);

}  // namespace sdnav::tools::plot
