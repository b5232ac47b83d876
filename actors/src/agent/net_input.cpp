#include "feudalnav/actors/agent/net_input.hpp"

#include <opencv2/imgproc.hpp>

#include "feudalnav/actors/vision/cv_image.hpp"

namespace fn::agent {

namespace {
void append_planes(const cv::Mat& m, float scale, std::vector<float>& out) {
  std::vector<cv::Mat> planes;
  cv::split(m, planes);
  for (const auto& p : planes) {
    cv::Mat f;
    p.convertTo(f, CV_32F, scale);
    if (scale != 1.0f / 255.0f) cv::min(cv::max(f, 0.0f), 1.0f, f);  // depth: clip to [0, 1]
    out.insert(out.end(), f.ptr<float>(), f.ptr<float>() + f.total());
  }
}
cv::Mat resized(const cv::Mat& m, int width, int height, int interpolation) {
  if (m.cols == width && m.rows == height) return m;
  cv::Mat r;
  cv::resize(m, r, cv::Size(width, height), 0, 0, interpolation);
  return r;
}
}  // namespace

namespace {
void append_views(const cv::Mat& rgb, const cv::Mat* depth, const cv::Mat* map, int frame_channels, int width, int height,
                  std::vector<float>& out) {
  append_planes(resized(rgb, width, height, cv::INTER_AREA), 1.0f / 255.0f, out);
  if (frame_channels >= 4) {
    if (!depth) throw std::runtime_error("this network needs depth: connect the depth input");
    append_planes(resized(*depth, width, height, cv::INTER_AREA), 1.0f / kDepthScale, out);
  }
  if (frame_channels >= 7) {
    if (!map) throw std::runtime_error("this network needs the memory proxy map: connect the map input");
    append_planes(resized(*map, width, height, cv::INTER_NEAREST), 1.0f / 255.0f, out);
  }
}
}  // namespace

void append_frame(const fn_Image& rgb, const fn_Image* depth, const fn_Image* map, int frame_channels, int width,
                  int height, std::vector<float>& out) {
  cv::Mat d, m;
  if (frame_channels >= 4 && depth) d = vision::depth_view(*depth, "network input depth");
  if (frame_channels >= 7 && map) m = vision::rgb_view(*map, "network input map");
  append_views(vision::rgb_view(rgb, "network input rgb"), d.empty() ? nullptr : &d, m.empty() ? nullptr : &m,
               frame_channels, width, height, out);
}

void append_frame(const std::uint8_t* rgb, const float* depth, int w, int h, const std::uint8_t* map, int map_w,
                  int map_h, int frame_channels, int width, int height, std::vector<float>& out) {
  const cv::Mat r(h, w, CV_8UC3, const_cast<std::uint8_t*>(rgb));
  cv::Mat d, m;
  if (depth) d = cv::Mat(h, w, CV_32FC1, const_cast<float*>(depth));
  if (map) m = cv::Mat(map_h, map_w, CV_8UC3, const_cast<std::uint8_t*>(map));
  append_views(r, depth ? &d : nullptr, map ? &m : nullptr, frame_channels, width, height, out);
}

}  // namespace fn::agent
