// Worker (the low level): turns waypoints into simulator actions with the
// paper's grid (worker_grid.hpp). One tick = one simulator action, so "t
// actions per waypoint" is the mid-level manager's clock (`every: t`):
//   - on the tick a waypoint arrives it is used directly;
//   - on the next ticks the worker re-finds it by matching a crop around it
//     (from the observation it was chosen on) into the new observation, and
//     uses the matches' mean (the old pixel when too few matches survive);
//   - a turn-then-forward cell takes two ticks; a new waypoint replaces what
//     is left of the previous plan.
// With probability epsilon the tick's action is a random one. The bottom-
// middle cell means "no action": since the next observation, and hence the
// next waypoint, would be the same, the worker spends the tick on a random
// turn instead (docs/AGENT.md). Stop (`stop_rule`): "depth", the paper's, when
// the matcher sees the goal (confidence > beta) and the depth at the matched
// centre is <= stop_distance; "position" when the matcher located the goal
// camera (GoalMatcher.locate) within stop_radius.
// Two rules against dithering, off by default (docs/AGENT.md): a single-frame
// WayNet can click lower-left and lower-right cells in turn for a whole
// episode, since nothing it sees says which way it has been turning
// (docs/RESULTS.md). `keep_turn_direction` keeps a run of turns on the spot
// going the way it started; `max_turns_in_place` replaces a turn on the spot by
// a forward move once that many came in a row.
// Looking around (`look_around_window`, off by default): an agent that passes
// near the goal facing away dithers there and sees few headings (docs/RESULTS.md,
// "Why failures that pass the goal do not stop"). When the last actions were
// mostly turns on the spot both ways, the worker turns a full circle instead,
// so the matcher sees every heading from where it stands; seeing the goal ends
// the circle early, so that the goal's waypoint takes over. `look_around_first`
// turns the same circle at the start of each episode, where the goal of a short
// episode is often in view in some heading; `look_around_every` turns it again
// after every so many forward moves, so that it looks in every heading from
// places spread along its path rather than where it dithers.
#include <deque>
#include <random>

#include "agent/stop_rule.hpp"
#include "feudalnav/actors/agent/worker_grid.hpp"
#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/registry.hpp"
#include "feudalnav/actors/vision/cv_image.hpp"
#include "feudalnav/actors/vision/keypoints.hpp"

namespace fn::actors {
namespace {

using namespace fn::agent;

/// Lowe's ratio for re-finding the waypoint's crop in the next frame: the goal matcher's default.
constexpr double kRefindRatio = 0.8;

class Worker : public Actor {
 public:
  Param<double> epsilon{this, "epsilon", 0.1, "probability of a random action", Range{0, 1}};
  Param<double> stop_distance{this, "stop_distance", 1.0, "stop when the seen goal's depth is at most this, metres",
                              Range{0, 100}};
  Param<std::string> stop_rule{this, "stop_rule", "depth",
                               "depth: the paper's (seen, depth at the match <= stop_distance); position: the "
                               "located goal within stop_radius",
                               OneOf{{"depth", "position"}}};
  Param<double> stop_radius{this, "stop_radius", 0.5, "stop_rule position: metres from the located goal",
                            Range{0, 100}};
  Param<int> crop{this, "crop", 48, "half-size of the crop around a waypoint, pixels", Range{4, 1024}};
  Param<std::string> detector{this, "detector", "orb", "keypoint detector for re-finding the waypoint",
                               OneOf{{"orb", "akaze", "sift"}}};
  Param<int> max_features{this, "max_features", 500, "keypoints per observation when re-finding", Range{16, 20000}};
  Param<int> min_matches{this, "min_matches", 6, "verified matches needed to move the waypoint", Range{4, 1000}};
  Param<bool> keep_turn_direction{this, "keep_turn_direction", false,
                                  "a run of turns on the spot keeps the direction of its first turn"};
  Param<int> max_turns_in_place{this, "max_turns_in_place", 0,
                                "after this many turns on the spot in a row, move forward instead (0 = no limit)",
                                Range{0, 100000}};
  Param<int> look_around_window{this, "look_around_window", 0,
                                "judge dithering over this many last actions; when it dithers, turn a full circle "
                                "(0 = never)",
                                Range{0, 100000}};
  Param<bool> look_around_first{this, "look_around_first", false,
                                "turn a full circle (look_around_circle) at the start of each episode"};
  Param<int> look_around_every{this, "look_around_every", 0,
                               "after this many forward moves since the last look-around (or the start), turn a "
                               "full circle (0 = never)",
                               Range{0, 100000}};
  Param<int> look_around_turns{this, "look_around_turns", 9,
                               "turns on the spot in the window that are dithering, at least a third of them each way",
                               Range{2, 100000}};
  Param<int> look_around_circle{this, "look_around_circle", 24, "turns of a look-around (24 x 15 degrees: a circle)",
                                Range{1, 100000}};
  Param<int> look_around_pause{this, "look_around_pause", 48, "actions after a look-around before another may start",
                               Range{0, 100000}};

  Input<fn_Image> rgb{this, "rgb"};
  Input<fn_Waypoint> waypoint{this, "waypoint"};
  Input<fn_GoalMatch> goal{this, "goal", Optional{}};
  Output<fn_Action> action{this, "action"};
  Output<fn_Waypoint> target{this, "target"};  ///< the waypoint the worker steered by this tick (for taps)

  bool is_agent() const override { return true; }

  void configure(Resources&) override {
    if (*look_around_window > 0 && *look_around_turns > *look_around_window)
      throw std::runtime_error(name() + ": look_around_turns (" + std::to_string(*look_around_turns) +
                               ") cannot exceed look_around_window (" + std::to_string(*look_around_window) + ")");
    stop_ = agent::StopRule{*stop_rule, *stop_distance, *stop_radius};
    matcher_ = std::make_unique<vision::KeypointMatcher>(vision::parse_detector(*detector), *max_features, kRefindRatio);
  }
  void reset(const EpisodeInfo&) override {
    plan_.clear();
    crop_features_ = {};
    turns_in_place_ = 0;
    run_direction_ = 0;
    recent_turns_.clear();
    circle_left_ = 0;
    pause_left_ = 0;
    look_arounds_ = 0;
    forward_since_circle_ = 0;
    if (*look_around_first) start_circle(kTurnLeft);
  }

  void fire(FireContext& ctx) override {
    const auto obs = rgb.latest();
    if (!obs) throw std::runtime_error(name() + ": no observation");
    const int w = int(obs->width), h = int(obs->height);
    std::uniform_real_distribution<double> coin(0.0, 1.0);
    const double draw = coin(ctx.rng());  // drawn every tick so the stream never depends on the path taken
    // An epsilon-random move (forward or a turn, never stop) and a random turn, both drawn every tick.
    static constexpr std::uint8_t kRandomMoves[] = {kForward, kTurnLeft, kTurnRight};
    static constexpr std::uint8_t kRandomTurns[] = {kTurnLeft, kTurnRight};
    const std::uint8_t random_action = kRandomMoves[std::uniform_int_distribution<int>(0, 2)(ctx.rng())];
    const std::uint8_t random_turn = kRandomTurns[std::uniform_int_distribution<int>(0, 1)(ctx.rng())];

    const bool looks_around = *look_around_window > 0 || *look_around_first || *look_around_every > 0;
    if (looks_around) ctx.report("look_arounds", double(look_arounds_));
    const auto g = goal.latest();
    const bool goal_this_tick = g && g->stamp.tick == ctx.tick();  // a match of this tick's frame
    const bool goal_seen = goal_this_tick && g->seen;
    if (goal_this_tick && stop_.stops(*g)) {
      // Which cue stopped the agent, for the episode's result: the keypoints' rule, or the view cue alone.
      ctx.report("stop_cue", stop_.stops_by_keypoints(*g) ? "keypoints" : "view");
      emit(kStop);
      return;
    }

    const auto wp = waypoint.latest();
    const bool new_waypoint = wp && wp->stamp.tick == ctx.tick();
    if (new_waypoint) {  // use it directly, remember its surroundings
      x_ = wp->x;
      y_ = wp->y;
      remember_crop(*obs);
      plan_ = grid_actions(x_, y_, w, h);
    }
    if (looks_around) {
      if (circle_left_ > 0 && goal_seen) end_circle();
      if (circle_left_ > 0) {  // the circle overrides the plan; the waypoint bookkeeping above stays current
        if (--circle_left_ == 0) end_circle();
        publish_target(wp ? wp->source : 0);
        emit(circle_direction_);
        return;
      }
    }
    if (plan_.empty()) {  // the last plan is spent (or a circle just ended): plan from the waypoint again
      if (!wp) throw std::runtime_error(name() + ": no waypoint yet (connect a mid-level manager firing at tick 0)");
      if (!new_waypoint) refind(*obs);
      plan_ = grid_actions(x_, y_, w, h);
    }
    publish_target(wp ? wp->source : 0);

    // A turn is "in place" unless it is the first half of a turn-then-forward pair.
    bool pair = plan_.size() == 2;
    std::uint8_t a = plan_.empty() ? random_turn : plan_.front();
    if (!plan_.empty()) plan_.erase(plan_.begin());
    const bool random = draw < *epsilon;
    if (random) {
      a = random_action;
      pair = false;
      plan_.clear();
    }
    const bool in_place = a != kForward && !pair;
    if (in_place && *keep_turn_direction) {
      if (run_direction_ == 0) run_direction_ = a;
      if (!random) a = run_direction_;  // epsilon's random actions stay random
    }
    turns_in_place_ = in_place ? turns_in_place_ + 1 : 0;
    if (*max_turns_in_place > 0 && turns_in_place_ > *max_turns_in_place) {
      a = kForward;
      plan_.clear();
      turns_in_place_ = 0;
    }
    if (a == kForward || pair) run_direction_ = 0;
    if (*look_around_window > 0) watch_for_dithering(in_place ? a : std::uint8_t(kForward));
    if (*look_around_every > 0 && a == kForward && ++forward_since_circle_ >= *look_around_every && !goal_seen)
      start_circle(kTurnLeft);  // from the next tick; not while the goal is in view
    emit(a);
  }

 private:
  void emit(std::uint8_t code) {
    auto a = action.make();
    a->code = code;
    action.write(a);
  }
  void publish_target(std::uint8_t source) {
    auto t = target.make();
    t->x = x_;
    t->y = y_;
    t->source = source;
    target.write(t);
  }
  /// Keeps the last look_around_window actions (a turn on the spot, or anything else as forward)
  /// and starts a circle, from the next tick, when they dither.
  void watch_for_dithering(std::uint8_t turn_or_forward) {
    recent_turns_.push_back(turn_or_forward);
    if (int(recent_turns_.size()) > *look_around_window) recent_turns_.pop_front();
    if (pause_left_ > 0) {
      --pause_left_;
      return;
    }
    int left = 0, right = 0;
    for (const std::uint8_t t : recent_turns_) left += t == kTurnLeft, right += t == kTurnRight;
    const int each_way = (*look_around_turns + 2) / 3;  // at least a third, rounded up
    if (left + right < *look_around_turns || left < each_way || right < each_way) return;
    start_circle(right > left ? kTurnRight : kTurnLeft);
  }
  void start_circle(std::uint8_t direction) {
    circle_left_ = *look_around_circle;
    circle_direction_ = direction;
    ++look_arounds_;
  }
  void end_circle() {
    circle_left_ = 0;
    pause_left_ = *look_around_pause;
    forward_since_circle_ = 0;
    recent_turns_.clear();
    plan_.clear();
    turns_in_place_ = 0;
    run_direction_ = 0;
  }
  void remember_crop(const fn_Image& obs) {
    const cv::Mat image = vision::rgb_view(obs, name() + ".rgb");
    cv::Mat mask = cv::Mat::zeros(image.rows, image.cols, CV_8U);
    const cv::Rect box = cv::Rect(int(x_) - *crop, int(y_) - *crop, 2 * *crop + 1, 2 * *crop + 1) &
                         cv::Rect(0, 0, image.cols, image.rows);
    if (box.area() > 0) mask(box).setTo(255);
    crop_features_ = matcher_->detect(image, mask);
  }
  void refind(const fn_Image& obs) {
    if (crop_features_.keypoints.size() < std::size_t(*min_matches)) return;
    const vision::Features here = matcher_->detect(vision::rgb_view(obs, name() + ".rgb"));
    const vision::MatchResult r = matcher_->match(crop_features_, here, vision::Geometry::Homography);
    if (r.inliers < *min_matches) return;
    x_ = r.mean.x;
    y_ = r.mean.y;
  }

  agent::StopRule stop_;
  std::unique_ptr<vision::KeypointMatcher> matcher_;
  vision::Features crop_features_;
  std::vector<std::uint8_t> plan_;
  float x_ = 0, y_ = 0;
  int turns_in_place_ = 0;      ///< turns on the spot in a row, up to this tick
  std::uint8_t run_direction_ = 0;  ///< the first turn of the current run on the spot (0: no run)
  std::deque<std::uint8_t> recent_turns_;  ///< the last look_around_window actions: kTurnLeft/Right on the spot, else kForward
  int circle_left_ = 0;                    ///< turns left of the current look-around (0: none)
  std::uint8_t circle_direction_ = kTurnLeft;
  int pause_left_ = 0;                     ///< actions before another look-around may start
  int look_arounds_ = 0;                   ///< look-arounds begun this episode (reported as look_arounds)
  int forward_since_circle_ = 0;           ///< forward moves since the last look-around ended (or the start)
};

}  // namespace
}  // namespace fn::actors

FEUDALNAV_REGISTER_ACTOR(fn::actors::Worker, "Worker",
                         "agent: waypoints to actions by the paper's grid, t actions per waypoint, epsilon-random, stop rule");
