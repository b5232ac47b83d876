#include "feudalnav/learning/waynet_learner.hpp"

#include <Eigen/Core>
#include <stdexcept>

#include "feudalnav/actors/agent/net_input.hpp"

namespace fn::learning {
namespace {
agent::MpmConfig map_config(const nets::Net& waynet, double alpha) {
  agent::MpmConfig c;
  c.alpha = alpha;
  c.map_width = waynet.spec().input_width, c.map_height = waynet.spec().input_height;  // as train waynet draws it
  return c;
}
}  // namespace

WayNetLearner::WayNetLearner(std::shared_ptr<const nets::Net> waynet, std::shared_ptr<const nets::Net> encoder,
                             double alpha)
    : waynet_(std::move(waynet)), encoder_(std::move(encoder)), map_(map_config(*waynet_, alpha)) {
  const nets::NetSpec& s = waynet_->spec();
  if (s.kind != "waynet") throw std::invalid_argument("DAgger's learner must be a WayNet, not a " + s.kind);
  if (nets::variant_has_map(s.variant) && (!encoder_ || encoder_->spec().kind != "encoder"))
    throw std::invalid_argument("a " + s.variant + " WayNet needs the high-level manager's encoder");
  frame_channels_ = nets::variant_frame_channels(s.variant);
  frames_ = nets::variant_frames(s.variant);
}

void WayNetLearner::reset() {
  map_.clear();
  history_.clear();
}

std::pair<float, float> WayNetLearner::click(const std::uint8_t* rgb, const float* depth, int w, int h) {
  const nets::NetSpec& s = waynet_->spec();
  std::vector<std::uint8_t> map_image;
  if (nets::variant_has_map(s.variant)) {
    const nets::NetSpec& es = encoder_->spec();
    std::vector<float> in, features(std::size_t(es.outputs));
    agent::append_frame(rgb, depth, w, h, nullptr, 0, 0, es.input_channels(), es.input_width, es.input_height, in);
    encoder_->forward(in.data(), 1, features.data());
    map_.add(Eigen::Map<const Eigen::VectorXf>(features.data(), long(features.size())));
    map_image = map_.draw();
  }
  std::vector<float> frame;
  agent::append_frame(rgb, depth, w, h, map_image.empty() ? nullptr : map_image.data(), s.input_width, s.input_height,
                      frame_channels_, s.input_width, s.input_height, frame);
  while (int(history_.size()) < frames_ - 1) history_.push_back(frame);  // the first frame stands in for earlier ones
  history_.push_back(std::move(frame));
  while (int(history_.size()) > frames_) history_.pop_front();
  std::vector<float> input;
  for (const auto& f : history_) input.insert(input.end(), f.begin(), f.end());
  float out[2];
  waynet_->forward(input.data(), 1, out);
  return {out[0] * float(w), out[1] * float(h)};
}

}  // namespace fn::learning
