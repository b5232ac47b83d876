// WayNet (the mid-level manager): a ResNet-18 from a model file regresses the
// pixel a person would click on the observation, for every input variant of
// the paper's Table 2 (rgb, rgbd, rgbd3, rgbd_mpm = FeudalNav, rgbd_mpm3 =
// Stacked FeudalNav; the model file says which). Stacked variants feed the
// current input and those of the two previous firings (oldest first; the
// first firing of an episode repeats its own). When the goal matcher sees the
// goal, its matched keypoints' mean replaces the prediction. It fires on its
// own clock: `every: t` gives the worker t actions per waypoint.
#include <deque>

#include "agent/goal_override.hpp"
#include "feudalnav/actors/agent/net_input.hpp"
#include "agent/shared_net.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn::actors {
namespace {

class WayNet : public Actor {
 public:
  Param<std::string> model{this, "model", Required{}, "WayNet model file (kind waynet)"};
  Param<std::string> variant{this, "variant", "", "expected input variant (checked against the model file; empty = any)"};

  Param<double> steer_confidence{this, "steer_confidence", 0,
                                 "also head for goal matches this confident, below beta (0 = only seen goals)",
                                 Range{0, 1}};
  // Off by default: on 2 cores a batch runs on one core while the other waits (docs/BENCHMARKS.md).
  Param<bool> batched{this, "batched", false, "join other pipelines' samples into one forward pass (same results)"};

  Input<fn_Image> rgb{this, "rgb"};
  Input<fn_Image> depth{this, "depth", Optional{}};
  Input<fn_Image> map{this, "map", Optional{}};
  Input<fn_GoalMatch> goal{this, "goal", Optional{}};
  Output<fn_Waypoint> waypoint{this, "waypoint"};

  bool is_agent() const override { return true; }

  void configure(Resources& resources) override {
    net_ = std::make_unique<agent::SharedNet>(resources, *model, "waynet", *batched);
    const nets::NetSpec& s = net_->spec();
    if (!variant->empty() && *variant != s.variant)
      throw std::runtime_error(name() + ": the graph expects variant '" + *variant + "' but " + *model + " is a '" +
                               s.variant + "' WayNet");
    frame_channels_ = nets::variant_frame_channels(s.variant);
    frames_ = nets::variant_frames(s.variant);
  }
  void reset(const EpisodeInfo&) override { history_.clear(); }

  void fire(FireContext& ctx) override {
    const auto obs = rgb.latest();
    if (!obs) throw std::runtime_error(name() + ": no observation");
    const nets::NetSpec& s = net_->spec();
    std::vector<float> frame;
    agent::append_frame(*obs, depth.latest().get(), map.latest().get(), frame_channels_, s.input_width, s.input_height,
                        frame);
    while (int(history_.size()) < frames_ - 1) history_.push_back(frame);  // episode start: repeat the first input
    history_.push_back(std::move(frame));
    while (int(history_.size()) > frames_) history_.pop_front();

    auto w = waypoint.make();
    const auto g = goal.latest();
    if (!agent::goal_override(g.get(), ctx.tick(), *w, *steer_confidence)) {
      std::vector<float> input;
      input.reserve(std::size_t(s.input_channels()) * std::size_t(s.input_height * s.input_width));
      for (const auto& f : history_) input.insert(input.end(), f.begin(), f.end());
      const std::vector<float> click = net_->run(input);
      w->x = click[0] * float(obs->width);
      w->y = click[1] * float(obs->height);
      w->source = 0;
    }
    waypoint.write(w);
  }

 private:
  std::unique_ptr<agent::SharedNet> net_;
  int frame_channels_ = 4, frames_ = 1;
  std::deque<std::vector<float>> history_;
};

}  // namespace
}  // namespace fn::actors

FEUDALNAV_REGISTER_ACTOR(fn::actors::WayNet, "WayNet",
                         "agent (mid level): learned click-point waypoint on the observation, goal override");
