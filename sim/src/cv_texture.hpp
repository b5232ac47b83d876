// Internal to sim/: OpenCV BGR images as the RGB8 bytes of scene Textures and
// Image8s. Shared by the procedural textures, the mesh loader and image I/O;
// keeps OpenCV out of the public headers.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "feudalnav/sim/scene.hpp"

namespace fn::sim::detail {

/// Row-major RGB8 bytes of an 8-bit BGR image.
inline std::vector<std::uint8_t> rgb_bytes_from_bgr(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);  // a fresh, continuous matrix
  return std::vector<std::uint8_t>(rgb.data, rgb.data + rgb.total() * rgb.elemSize());
}

inline Texture texture_from_bgr(const cv::Mat& bgr, const std::string& name) {
  Texture t;
  t.name = name;
  t.width = bgr.cols;
  t.height = bgr.rows;
  t.rgb = rgb_bytes_from_bgr(bgr);
  return t;
}

}  // namespace fn::sim::detail
