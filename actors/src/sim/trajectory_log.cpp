// TrajectoryLog: records the agent's poses from the privileged ground truth and
// reports them at the episode's end as the text "trajectory" ("x y z yaw"
// per pose, ';' between poses), for top-down maps and videos drawn after the
// run (`feudalnav bench` adds it to a graph in memory). It only reads, so the
// other actors' results are the same with or without it.
#include <cstdio>
#include <string>

#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn::actors {
namespace {

class TrajectoryLog : public Actor {
 public:
  Input<fn_GroundTruth> ground_truth{this, "ground_truth"};

  bool is_privileged_sink() const override { return true; }  // it draws maps; nothing it writes steers the agent
  Param<int> episodes_below{this, "episodes_below", 0,
                            "record only episodes whose id is below this (0 = every episode)", Range{0, 2e9}};

  void reset(const EpisodeInfo& episode) override {
    active_ = *episodes_below == 0 || episode.id < std::uint64_t(*episodes_below);
    text_.clear();
  }

  void fire(FireContext& ctx) override {
    const auto gt = ground_truth.latest();
    if (!active_ || !gt) return;
    char pose[96];
    std::snprintf(pose, sizeof pose, "%s%.4f %.4f %.4f %.5f", text_.empty() ? "" : ";", gt->position[0], gt->position[1],
                  gt->position[2], gt->yaw);
    text_ += pose;
    if (gt->finished) ctx.report("trajectory", text_);
  }

 private:
  bool active_ = false;
  std::string text_;
};

}  // namespace
}  // namespace fn::actors

FEUDALNAV_REGISTER_ACTOR(fn::actors::TrajectoryLog, "TrajectoryLog",
                         "records the ground-truth poses of an episode and reports them as text (maps, videos)");
