#include "tools/python/render.h"

#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "tools/plot/canvas.h"
#include "tools/plot/flight_view.h"
#include "tools/plot/palette.h"
#include "tools/plot/top_view.h"

namespace sdnav::python {

void draw_flight_rgb(const envs::Scene& scene, const std::vector<envs::TrajectoryRow>& rows, std::uint8_t* rgb) {
  namespace plot = tools::plot;
  const int step = rows.empty() ? 0 : rows.back().step;
  const envs::Outcome outcome = rows.empty() ? envs::Outcome::none : rows.back().event;
  plot::TopView view;
  view.title = "step " + std::to_string(step) +
               (outcome == envs::Outcome::none ? "" : ": " + std::string(envs::to_string(outcome)));
  view.scene = plot::scene_view(scene, plot::set_in_force(scene, step));
  plot::PathView path = plot::path_view("uav", rows, rows.size());
  path.label = "UAV";
  view.paths.push_back(std::move(path));
  cv::Mat bgr(kRenderHeight, kRenderWidth, CV_8UC3, plot::kBackground);  // OpenCV draws BGR
  plot::Canvas canvas(bgr, 1.0);
  plot::draw_top_view(canvas, {0, 0, kRenderWidth, kRenderHeight}, view);
  cv::Mat out(kRenderHeight, kRenderWidth, CV_8UC3, rgb);
  cv::cvtColor(bgr, out, cv::COLOR_BGR2RGB);
}

}  // namespace sdnav::python
