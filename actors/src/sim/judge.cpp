// ImageGoalJudge: scores an episode from the privileged ground truth with the
// NRNS rules (docs/sim-navigation.md), through sim::score_episode: success = the agent
// stopped within success_distance (Euclidean) of the goal before the action
// limit; SPL = success * l / max(l, p). Beside them, for the failures' why:
// closest_to_goal, the least Euclidean distance to the goal over the episode's
// ticks, so that an episode that came within the success distance and did not
// stop there is told from one that never came near; and that distance itself.
#include <algorithm>
#include <limits>

#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/registry.hpp"
#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/metrics.hpp"

namespace fn::actors {
namespace {

class ImageGoalJudge : public Actor {
 public:
  Input<fn_GroundTruth> ground_truth{this, "ground_truth"};

  bool is_privileged_sink() const override { return true; }  // it scores; nothing it writes steers the agent
  Param<double> success_distance{this, "success_distance", 1.0, "metres, Euclidean", Range{0.01, 100}};
  void reset(const EpisodeInfo&) override { closest_ = std::numeric_limits<double>::infinity(); }
  void fire(FireContext& ctx) override {
    const auto gt = ground_truth.latest();
    if (!gt) return;
    closest_ = std::min(closest_, gt->euclidean_to_goal);
    if (!gt->finished) return;
    sim::MetricsConfig rules;
    rules.success_distance = float(*success_distance);
    rules.max_actions = std::numeric_limits<int>::max();  // the simulator ends the episode at its own limit
    const sim::EpisodeMetrics m = sim::score_episode(gt->stopped, int(gt->actions), float(gt->euclidean_to_goal),
                                                     float(gt->path_length), float(gt->shortest_length), rules);
    ctx.report("success", m.success ? 1.0 : 0.0);
    ctx.report("spl", m.spl);
    ctx.report("distance_to_goal", m.distance_to_goal);
    ctx.report("path_length", m.path_length);
    ctx.report("shortest_length", m.shortest_length);
    ctx.report("actions", double(m.num_actions));
    ctx.report("closest_to_goal", closest_);
    ctx.report("success_distance", *success_distance);  // so a reader of closest_to_goal knows what "near" was
    ctx.report("category", gt->category < 6 ? sim::Category::from_index(gt->category).name() : "unknown");
  }

 private:
  double closest_ = std::numeric_limits<double>::infinity();  ///< least Euclidean distance to the goal so far
};

}  // namespace
}  // namespace fn::actors

FEUDALNAV_REGISTER_ACTOR(fn::actors::ImageGoalJudge, "ImageGoalJudge", "scores episodes: success, SPL, distances");
