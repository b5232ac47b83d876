// Views of fn::Image messages as OpenCV matrices (no copy), checked against
// what the actor expects, so that a wrong wiring fails with a clear message.
#pragma once

#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

#include "feudalnav/framework/messages.hpp"

namespace fn::vision {

/// An 8-bit RGB image as a CV_8UC3 view (RGB order, as the simulator writes).
inline cv::Mat rgb_view(const fn_Image& img, const std::string& what) {
  if (img.encoding != 0 || img.channels != 3)
    throw std::runtime_error(what + ": expected an 8-bit RGB image, got " + std::to_string(img.channels) +
                             " channels of encoding " + std::to_string(img.encoding));
  return cv::Mat(int(img.height), int(img.width), CV_8UC3, const_cast<std::uint8_t*>(pixels(img)));
}

/// A float depth image (metres) as a CV_32FC1 view.
inline cv::Mat depth_view(const fn_Image& img, const std::string& what) {
  if (img.encoding != 1 || img.channels != 1)
    throw std::runtime_error(what + ": expected a float depth image, got " + std::to_string(img.channels) +
                             " channels of encoding " + std::to_string(img.encoding));
  return cv::Mat(int(img.height), int(img.width), CV_32FC1, const_cast<std::uint8_t*>(pixels(img)));
}

/// The median of the positive depths in a (2r+1)^2 window around (x, y); 0 if none.
float depth_at(const cv::Mat& depth, float x, float y, int r);

}  // namespace fn::vision
