// Image files through OpenCV (kept out of the public headers): PNG writing for
// Image8 and depth, image reading, depth previews.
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
  im.rgb = detail::rgb_bytes_from_bgr(bgr);
  for (int i = 0; i < f.width * f.height; ++i)
    if (f.depth[i] <= 0.0f) im.rgb[3 * i] = im.rgb[3 * i + 1] = im.rgb[3 * i + 2] = 0;  // no reading: black
  return im;
}

namespace {
/// cv::imwrite that throws std::runtime_error naming the file, whichever way it fails.
void imwrite_or_throw(const std::string& path, const cv::Mat& m) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, m);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot write PNG: " + e.what());
  }
  if (!ok) throw std::runtime_error(path + ": cannot write PNG (bad directory or extension?)");
}
}  // namespace

void write_png(const std::string& path, const Image8& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3)
    throw std::runtime_error(path + ": cannot write PNG: image size and data do not match");
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<unsigned char*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  imwrite_or_throw(path, bgr);
}

void write_depth_png16(const std::string& path, const RgbdFrame& f) {
  cv::Mat mm(f.height, f.width, CV_16UC1);
  for (int i = 0; i < f.width * f.height; ++i)
    mm.at<std::uint16_t>(i / f.width, i % f.width) =
        static_cast<std::uint16_t>(std::clamp(std::lround(f.depth[i] * 1000.0f), 0L, 65535L));
  imwrite_or_throw(path, mm);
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
