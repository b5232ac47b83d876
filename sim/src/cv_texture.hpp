// Internal to sim/: an OpenCV BGR image as a scene Texture (RGB8). Shared by
// the procedural textures and the mesh loader; keeps OpenCV out of scene.hpp.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "feudalnav/sim/scene.hpp"

namespace fn::sim::detail {

inline Texture texture_from_bgr(const cv::Mat& bgr, const std::string& name) {
  Texture t;
  t.name = name;
  t.width = bgr.cols;
  t.height = bgr.rows;
  t.rgb.resize(static_cast<std::size_t>(t.width) * t.height * 3);
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const auto c = bgr.at<cv::Vec3b>(y, x);
      std::uint8_t* p = &t.rgb[(static_cast<std::size_t>(y) * t.width + x) * 3];
      p[0] = c[2];
      p[1] = c[1];
      p[2] = c[0];
    }
  return t;
}

}  // namespace fn::sim::detail
