// ImageGoalJudge: scores an episode from the privileged ground truth with the
// NRNS rules (REFERENCE.md): success = the agent stopped within
// success_distance (Euclidean) of the goal before the action limit;
// SPL = success * l / max(l, p).
#include <algorithm>

#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/registry.hpp"
#include "feudalnav/sim/episodes.hpp"

namespace fn::actors {
namespace {

class ImageGoalJudge : public Actor {
 public:
  Input<fn_GroundTruth> ground_truth{this, "ground_truth"};
  Param<double> success_distance{this, "success_distance", 1.0, "metres, Euclidean", Range{0.01, 100}};
  void fire(FireContext& ctx) override {
    const auto gt = ground_truth.latest();
    if (!gt || !gt->finished) return;
    const bool success = gt->stopped && gt->euclidean_to_goal <= *success_distance;
    const double l = gt->shortest_length, p = gt->path_length;
    ctx.report("success", success ? 1.0 : 0.0);
    ctx.report("spl", success ? l / std::max(l, p) : 0.0);
    ctx.report("distance_to_goal", gt->euclidean_to_goal);
    ctx.report("path_length", p);
    ctx.report("shortest_length", l);
    ctx.report("actions", double(gt->actions));
    ctx.report("category", gt->category < 6 ? sim::Category::from_index(gt->category).name() : "unknown");
  }
};

}  // namespace
}  // namespace fn::actors

FEUDALNAV_REGISTER_ACTOR(fn::actors::ImageGoalJudge, "ImageGoalJudge", "scores episodes: success, SPL, distances");
