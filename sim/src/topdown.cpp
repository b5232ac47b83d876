// Top-down maps like Habitat's, drawn with OpenCV.
#include "feudalnav/sim/topdown.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "feudalnav/sim/agent.hpp"
#include "topdown_internal.hpp"

namespace fn::sim {

namespace detail {

cv::Mat draw_cells(const NavGrid& g, float ppm) {
  cv::Mat cells(g.height(), g.width(), CV_8UC3);
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i) {
      cv::Vec3b c;
      switch (g.state(i, j)) {
        case CellState::Void: c = {255, 255, 255}; break;
        case CellState::Blocked: c = {90, 90, 90}; break;
        case CellState::NearObstacle: c = {175, 175, 175}; break;
        case CellState::Navigable: c = {222, 233, 245}; break;
      }
      cells.at<cv::Vec3b>(j, i) = c;
    }
  const int w = std::max(1, static_cast<int>(std::lround(static_cast<float>(g.width()) * g.cell_size() * ppm)));
  const int h = std::max(1, static_cast<int>(std::lround(static_cast<float>(g.height()) * g.cell_size() * ppm)));
  cv::Mat out;
  cv::resize(cells, out, cv::Size(w, h), 0, 0, cv::INTER_NEAREST);
  return out;
}

void draw_agent(cv::Mat& rgb, const NavGrid& g, float ppm, const Eigen::Vector3f& p, float yaw,
                const cv::Scalar& colour) {
  const cv::Point2f c = to_pixel(g, ppm, p.x(), p.z());
  const float r = std::max(3.0f, g.config().agent_radius * ppm * 1.5f);
  const Eigen::Vector3f f = yaw_forward(yaw);
  const cv::Point2f tip = c + cv::Point2f(f.x(), f.z()) * (2.2f * r);
  cv::circle(rgb, c, static_cast<int>(r), colour, cv::FILLED, cv::LINE_AA);
  cv::line(rgb, c, tip, colour, std::max(1, static_cast<int>(r / 2)), cv::LINE_AA);
}

void draw_overlay(cv::Mat& rgb, const NavGrid& g, const TopDownOverlay& o, float ppm) {
  const int thick = std::max(1, static_cast<int>(std::lround(ppm / 20.0f)));
  for (std::size_t k = 1; k < o.trajectory.size(); ++k)
    cv::line(rgb, to_pixel(g, ppm, o.trajectory[k - 1].x(), o.trajectory[k - 1].z()),
             to_pixel(g, ppm, o.trajectory[k].x(), o.trajectory[k].z()), cv::Scalar(30, 90, 230), thick, cv::LINE_AA);
  if (o.has_goal) {
    const cv::Point2f c = to_pixel(g, ppm, o.goal.x(), o.goal.z());
    const int r = std::max(4, static_cast<int>(0.2f * ppm));
    cv::circle(rgb, c, r, cv::Scalar(220, 30, 30), cv::FILLED, cv::LINE_AA);
    cv::circle(rgb, c, r, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  if (o.has_start) draw_agent(rgb, g, ppm, o.start, o.start_yaw, cv::Scalar(20, 160, 40));
}

}  // namespace detail

Image8 draw_topdown_map(const NavGrid& grid, const TopDownOverlay& overlay, float pixels_per_meter) {
  if (!(pixels_per_meter > 0.0f) || grid.width() <= 0 || grid.height() <= 0)
    throw std::runtime_error("draw_topdown_map: empty grid or non-positive scale");
  if (static_cast<double>(grid.width()) * grid.cell_size() * pixels_per_meter *
          static_cast<double>(grid.height()) * grid.cell_size() * pixels_per_meter > 1e8)
    throw std::runtime_error("draw_topdown_map: image would exceed 100 Mpixels; lower pixels_per_meter");
  cv::Mat m = detail::draw_cells(grid, pixels_per_meter);
  detail::draw_overlay(m, grid, overlay, pixels_per_meter);
  Image8 out;
  out.width = m.cols;
  out.height = m.rows;
  out.rgb.assign(m.data, m.data + static_cast<std::size_t>(m.cols) * m.rows * 3);
  return out;
}

}  // namespace fn::sim
