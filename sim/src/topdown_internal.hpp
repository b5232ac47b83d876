// Internal to sim/src: drawing helpers shared by topdown.cpp and video.cpp.
#pragma once

#include <opencv2/core.hpp>

#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/topdown.hpp"

namespace fn::sim::detail {

/// World (x, z) to map pixel for a grid drawn at `ppm` pixels per metre.
inline cv::Point2f to_pixel(const NavGrid& g, float ppm, float x, float z) {
  return {(x - g.origin().x()) * ppm, (z - g.origin().y()) * ppm};
}

/// The grid's cells as an RGB image (cv::Mat CV_8UC3, channels in RGB order).
cv::Mat draw_cells(const NavGrid& grid, float ppm);
/// Draws trajectory, start and goal of the overlay onto an RGB map image.
void draw_overlay(cv::Mat& rgb, const NavGrid& grid, const TopDownOverlay& overlay, float ppm);
/// Draws the agent as a disc with a heading line.
void draw_agent(cv::Mat& rgb, const NavGrid& grid, float ppm, const Eigen::Vector3f& p, float yaw,
                const cv::Scalar& rgb_colour);

}  // namespace fn::sim::detail
