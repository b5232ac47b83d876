// Image files through OpenCV (kept out of the public headers).
#include "cv_texture.hpp"
#include "feudalnav/sim/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace fn::sim {

Image8 frame_rgb(const RgbdFrame& f) {
  Image8 im;
  im.width = f.width;
  im.height = f.height;
  im.rgb.assign(f.rgb.begin(), f.rgb.end());
  return im;
}

Image8 colorize_depth(const RgbdFrame& f, float max_depth) {
  cv::Mat gray(f.height, f.width, CV_8UC1);
  for (int i = 0; i < f.width * f.height; ++i) {
    const float d = f.depth[i];
    gray.data[i] = d <= 0.0f ? 0 : static_cast<unsigned char>(std::clamp(255.0f * (1.0f - d / max_depth), 1.0f, 255.0f));
  }
  cv::Mat bgr;
  cv::applyColorMap(gray, bgr, cv::COLORMAP_INFERNO);
  Image8 im;
  im.width = f.width;
  im.height = f.height;
  im.rgb.resize(static_cast<std::size_t>(f.width) * f.height * 3);
  for (int i = 0; i < f.width * f.height; ++i) {
    const bool none = f.depth[i] <= 0.0f;
    for (int c = 0; c < 3; ++c) im.rgb[3 * i + c] = none ? 0 : bgr.data[3 * i + 2 - c];
  }
  return im;
}

void write_depth_png16(const std::string& path, const RgbdFrame& f) {
  cv::Mat mm(f.height, f.width, CV_16UC1);
  for (int i = 0; i < f.width * f.height; ++i)
    mm.at<std::uint16_t>(i / f.width, i % f.width) =
        static_cast<std::uint16_t>(std::clamp(std::lround(f.depth[i] * 1000.0f), 0L, 65535L));
  bool ok = false;
  try {
    ok = cv::imwrite(path, mm);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot write PNG: " + e.what());
  }
  if (!ok) throw std::runtime_error(path + ": cannot write PNG (bad directory or extension?)");
}

Image8 read_image(const std::string& path) {
  cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error(path + ": cannot read image (missing file or not a PNG/JPEG)");
  Image8 im;
  im.width = bgr.cols;
  im.height = bgr.rows;
  im.rgb = detail::rgb_bytes_from_bgr(bgr);
  return im;
}

}  // namespace fn::sim
