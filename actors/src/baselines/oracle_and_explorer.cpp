// Baseline agents: a shortest-path oracle (privileged: an upper bound, not an
// agent) and a learning-free depth explorer (an agent: RGB-D only).
#include <random>

#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn::actors {
namespace {

/// Follows the greedy shortest path the simulator computes: what a perfect
/// navigator would do. Reads ground truth, so it may never be an agent.
class ShortestPathOracle : public Actor {
 public:
  Input<fn_GroundTruth> ground_truth{this, "ground_truth"};
  Output<fn_Action> action{this, "action"};
  void fire(FireContext&) override {
    auto a = action.make();
    const auto gt = ground_truth.latest();
    a->code = gt ? gt->oracle_action : 0;
    action.write(a);
  }
};

/// Walks forward while the centre of the depth image is clear, otherwise
/// turns (a seeded random way, kept until clear). Never sees the goal.
class DepthExplorer : public Actor {
 public:
  Input<fn_Image> depth{this, "depth"};
  Output<fn_Action> action{this, "action"};
  Param<double> clearance{this, "clearance", 0.6, "metres of free depth needed to move forward", Range{0.05, 10}};
  Param<int> stop_after{this, "stop_after", -1, "call stop after this many actions (-1: never)", Range{-1, 100000}};
  bool is_agent() const override { return true; }
  void reset(const EpisodeInfo&) override {
    turning_ = 0;
    count_ = 0;
  }
  void fire(FireContext& ctx) override {
    auto a = action.make();
    const auto d = depth.latest();
    ++count_;
    if (*stop_after >= 0 && count_ > *stop_after) {
      a->code = 0;
    } else if (d && d->encoding == 1 && d->channels == 1) {
      const auto* z = depth_values(*d);
      // The nearest depth in a central window a third of the image wide.
      float nearest = 1e9f;
      for (std::uint32_t y = d->height / 3; y < 2 * d->height / 3; ++y)
        for (std::uint32_t x = d->width / 3; x < 2 * d->width / 3; ++x) {
          const float v = z[y * d->width + x];
          if (v > 0 && v < nearest) nearest = v;
        }
      if (nearest > *clearance) {
        turning_ = 0;
        a->code = 1;
      } else {
        if (turning_ == 0) turning_ = std::bernoulli_distribution(0.5)(ctx.rng()) ? 2 : 3;
        a->code = std::uint8_t(turning_);
      }
    } else {
      a->code = 2;
    }
    action.write(a);
  }

 private:
  int turning_ = 0, count_ = 0;
};

}  // namespace
}  // namespace fn::actors

FEUDALNAV_REGISTER_ACTOR(fn::actors::ShortestPathOracle, "ShortestPathOracle",
                         "privileged baseline: the simulator's greedy shortest-path action");
FEUDALNAV_REGISTER_ACTOR(fn::actors::DepthExplorer, "DepthExplorer",
                         "learning-free agent: forward while depth is clear, else turn");
