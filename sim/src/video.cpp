// Episode videos: observation | top-down map, written with cv::VideoWriter.
#include "feudalnav/sim/video.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <vector>

#include "topdown_internal.hpp"

namespace fn::sim {

struct EpisodeVideoWriter::Impl {
  std::string path;
  const NavGrid* grid = nullptr;
  VideoConfig cfg;
  cv::VideoWriter writer;
  cv::Mat map_base;  // RGB
  cv::Mat goal_image;  // RGB
  bool has_goal = false;
  Eigen::Vector3f goal{0, 0, 0};
  std::vector<Eigen::Vector3f> trajectory;
  cv::Size frame_size;
  int frames = 0;
};

namespace {
cv::Mat as_mat(const Image8& im, const std::string& what) {
  if (im.width <= 0 || im.height <= 0 ||
      im.rgb.size() != static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height) * 3)
    throw std::runtime_error(what + ": image size and data do not match");
  return cv::Mat(im.height, im.width, CV_8UC3, const_cast<unsigned char*>(im.rgb.data())).clone();
}
cv::Mat fit_height(const cv::Mat& m, int h) {
  const int w = std::max(1, static_cast<int>(std::lround(static_cast<double>(m.cols) * h / m.rows)));
  cv::Mat out;
  cv::resize(m, out, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  return out;
}
}  // namespace

EpisodeVideoWriter::EpisodeVideoWriter(const std::string& path, const NavGrid& grid, const VideoConfig& config)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->grid = &grid;
  impl_->cfg = config;
  if (config.frame_height < 16 || !(config.fps > 0)) throw std::runtime_error(path + ": bad video configuration");
  impl_->map_base = detail::draw_cells(grid, config.pixels_per_meter);
}

EpisodeVideoWriter::~EpisodeVideoWriter() {
  try {
    close();
  } catch (...) {
  }
}

void EpisodeVideoWriter::set_goal(const Eigen::Vector3f& goal, const Image8* goal_image) {
  impl_->has_goal = true;
  impl_->goal = goal;
  if (goal_image) impl_->goal_image = as_mat(*goal_image, impl_->path + " (goal image)");
}

void EpisodeVideoWriter::add_frame(const Image8& observation, const AgentState& pose) {
  Impl& s = *impl_;
  const int H = s.cfg.frame_height;
  cv::Mat obs = fit_height(as_mat(observation, s.path + " (observation)"), H);
  if (!s.goal_image.empty()) {
    cv::Mat inset = fit_height(s.goal_image, std::max(8, H / 4));
    if (inset.cols <= obs.cols) {
      const cv::Rect r(obs.cols - inset.cols, 0, inset.cols, inset.rows);
      inset.copyTo(obs(r));
      cv::rectangle(obs, r, cv::Scalar(220, 30, 30), 2);
    }
  }
  s.trajectory.push_back(pose.position);
  cv::Mat map = s.map_base.clone();
  TopDownOverlay o;
  o.trajectory = s.trajectory;
  o.has_goal = s.has_goal;
  o.goal = s.goal;
  detail::draw_overlay(map, *s.grid, o, s.cfg.pixels_per_meter);
  detail::draw_agent(map, *s.grid, s.cfg.pixels_per_meter, pose.position, pose.yaw, cv::Scalar(20, 160, 40));
  map = fit_height(map, H);
  cv::Mat frame;
  cv::hconcat(obs, map, frame);
  if (!s.writer.isOpened()) {
    s.frame_size = cv::Size(frame.cols + (frame.cols & 1), H + (H & 1));
    s.writer.open(s.path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), s.cfg.fps, s.frame_size, true);
    if (!s.writer.isOpened()) throw std::runtime_error(s.path + ": OpenCV cannot open an mp4v video writer");
  }
  cv::Mat bgr(s.frame_size, CV_8UC3, cv::Scalar(0, 0, 0));
  const cv::Rect roi(0, 0, std::min(frame.cols, s.frame_size.width), std::min(frame.rows, s.frame_size.height));
  cv::cvtColor(frame(roi), bgr(roi), cv::COLOR_RGB2BGR);
  s.writer.write(bgr);
  ++s.frames;
}

void EpisodeVideoWriter::close() {
  if (impl_ && impl_->writer.isOpened()) impl_->writer.release();
}

int EpisodeVideoWriter::frames() const { return impl_->frames; }

}  // namespace fn::sim
