// The worker as an actor, driven by scripted inputs: the grid's action pairs
// span ticks, a new waypoint replaces what is left of a plan, the stop rule
// needs both a seen goal and a near depth (or, by position, a located goal
// within the radius), epsilon randomises, the bottom-middle cell turns, and
// the anti-dithering rules hold a run of turns on the spot to one direction and
// break it with a forward move.
#include <gtest/gtest.h>

#include "feudalnav/actors/nav_messages.hpp"
#include "feudalnav/framework/executor.hpp"
#include "feudalnav/framework/registry.hpp"

namespace {

using namespace fn;

/// A plain grey 160 x 120 RGB frame every tick (nothing for keypoints to find).
class GreyCamera : public Actor {
 public:
  Output<fn_Image> rgb{this, "rgb"};
  void fire(FireContext&) override {
    auto img = make_image(160, 120, 3, 0);
    std::fill(img->data._buffer, img->data._buffer + 160 * 120 * 3, 128);
    rgb.write(img);
  }
};

/// The same waypoint at every firing, or x and x2 in turn (a dithering WayNet).
class FixedWaypoint : public Actor {
 public:
  Param<double> x{this, "x", 80, "pixel"};
  Param<double> y{this, "y", 30, "pixel"};
  Param<double> x2{this, "x2", -1, "every other firing's x (< 0: always x)"};
  Output<fn_Waypoint> waypoint{this, "waypoint"};
  void reset(const EpisodeInfo&) override { firings_ = 0; }
  void fire(FireContext&) override {
    auto w = waypoint.make();
    w->x = float(*x2 >= 0 && firings_++ % 2 == 1 ? *x2 : *x), w->y = float(*y);
    waypoint.write(w);
  }

 private:
  int firings_ = 0;
};

/// The goal seen from tick `seen_from` on, at `depth` metres.
class ScriptedGoal : public Actor {
 public:
  Param<int> seen_from{this, "seen_from", 1000, "tick"};
  Param<double> depth{this, "depth", 0.8, "metres"};
  Param<double> ahead{this, "ahead", -1, "located goal metres ahead (< 0: not located)"};
  Param<int> view_near_from{this, "view_near_from", 1000, "tick from which the view cue says the goal is here"};
  Output<fn_GoalMatch> match{this, "match"};
  void fire(FireContext& ctx) override {
    auto m = match.make();
    m->seen = int(ctx.tick()) >= *seen_from;
    m->confidence = m->seen ? 0.9f : 0.1f;
    m->inliers = m->seen ? 100 : 2;
    m->x = 80, m->y = 30, m->depth = float(*depth);
    m->located = m->seen && *ahead >= 0;
    if (m->located) m->goal_forward = float(*ahead), m->goal_right = 0.1f, m->aim_x = 80, m->aim_y = 60;
    m->view_near = int(ctx.tick()) >= *view_near_from;
    m->view_similarity = m->view_near ? 0.8f : 0.2f;
    match.write(m);
  }
};

/// Writes the actions as letters: S stop, F forward, L left, R right; ends at stop.
class ActionLog : public Actor {
 public:
  Input<fn_Action> action{this, "action"};
  void reset(const EpisodeInfo&) override { log_.clear(); }
  void fire(FireContext& ctx) override {
    const auto a = action.latest();
    log_ += "SFLR"[a->code];
    ctx.report("actions", log_);
    if (a->code == 0) ctx.end_episode("stop");
  }

 private:
  std::string log_;
};

FEUDALNAV_REGISTER_ACTOR(GreyCamera, "TestGreyCamera", "test: grey frames");
FEUDALNAV_REGISTER_ACTOR(FixedWaypoint, "TestFixedWaypoint", "test: a fixed waypoint");
FEUDALNAV_REGISTER_ACTOR(ScriptedGoal, "TestScriptedGoal", "test: goal seen from a tick on");
FEUDALNAV_REGISTER_ACTOR(ActionLog, "TestActionLog", "test: actions as letters");

/// One episode of the worker between the scripted actors, `ticks` long (or until it stops).
EpisodeResult run_worker(const std::string& worker_params, const std::string& waypoint_params,
                         const std::string& goal_params, int ticks) {
  const GraphSpec g = parse_graph(R"(
name: worker_test
max_ticks: )" + std::to_string(ticks) + R"(
actors:
  camera: {type: TestGreyCamera}
  mlm:    {type: TestFixedWaypoint, clock: {every: 2}, params: )" + waypoint_params + R"(}
  goal:   {type: TestScriptedGoal, params: )" + goal_params + R"(}
  worker: {type: Worker, params: )" + worker_params + R"(}
  log:    {type: TestActionLog}
connect:
  - camera.rgb -> worker.rgb
  - mlm.waypoint -> worker.waypoint
  - goal.match -> worker.goal
  - worker.action -> log.action
)", "worker_test.yaml");
  ExecutorOptions o;
  o.threads = 1;
  Executor ex(g, o);
  const auto r = ex.run(make_episodes(1, 5));
  EXPECT_EQ(r.at(0).status, "ok") << r.at(0).error;
  return r.at(0);
}

std::string actions(const std::string& worker_params, const std::string& waypoint_params = "{}",
                    const std::string& goal_params = "{}", int ticks = 12) {
  return run_worker(worker_params, waypoint_params, goal_params, ticks).texts.at("actions");
}

TEST(Worker, ATurnThenForwardCellTakesBothTicksOfItsWaypoint) {
  EXPECT_EQ(actions("{epsilon: 0}", "{x: 10, y: 30}"), "LFLFLFLFLFLF");
  EXPECT_EQ(actions("{epsilon: 0}", "{x: 150, y: 30}"), "RFRFRFRFRFRF");
  EXPECT_EQ(actions("{epsilon: 0}", "{x: 80, y: 30}"), "FFFFFFFFFFFF");
  EXPECT_EQ(actions("{epsilon: 0}", "{x: 10, y: 110}"), "LLLLLLLLLLLL");
}

TEST(Worker, StopsWhenTheViewCueSaysTheGoalIsHereWhateverTheKeypointsSay) {
  // The goal's keypoints are never seen, as on a plain wall; the second cue alone stops the agent.
  EXPECT_EQ(actions("{epsilon: 0, stop_rule: position}", "{x: 80, y: 30}", "{view_near_from: 3}"), "FFFS");
  EXPECT_EQ(actions("{epsilon: 0, stop_rule: depth}", "{x: 80, y: 30}", "{view_near_from: 3}"), "FFFS");
  EXPECT_EQ(actions("{epsilon: 0, stop_rule: position}", "{x: 80, y: 30}", "{}"), "FFFFFFFFFFFF");
}

TEST(Worker, StopsOnlyWhenTheGoalIsSeenAndNear) {
  EXPECT_EQ(actions("{epsilon: 0}", "{x: 80, y: 30}", "{seen_from: 5, depth: 0.8}"), "FFFFFS");
  EXPECT_EQ(actions("{epsilon: 0}", "{x: 80, y: 30}", "{seen_from: 5, depth: 1.5}"), "FFFFFFFFFFFF");
  EXPECT_EQ(actions("{epsilon: 0, stop_distance: 2}", "{x: 80, y: 30}", "{seen_from: 5, depth: 1.5}"), "FFFFFS");
  EXPECT_EQ(actions("{epsilon: 0}", "{x: 80, y: 30}", "{seen_from: 5, depth: 0}"), "FFFFFFFFFFFF");  // unknown depth
}

TEST(Worker, ThePositionRuleStopsOnlyWithinTheRadiusOfTheLocatedGoal) {
  const std::string rule = "{epsilon: 0, stop_rule: position, stop_radius: 0.5}";
  EXPECT_EQ(actions(rule, "{x: 80, y: 30}", "{seen_from: 5, depth: 3, ahead: 0.3}"), "FFFFFS");
  EXPECT_EQ(actions(rule, "{x: 80, y: 30}", "{seen_from: 5, depth: 0.5, ahead: 0.6}"), "FFFFFFFFFFFF");
  EXPECT_EQ(actions(rule, "{x: 80, y: 30}", "{seen_from: 5, depth: 0.5}"), "FFFFFFFFFFFF");  // seen, not located
}

TEST(Worker, AnUnknownStopRuleIsRefusedByName) {
  try {
    actions("{stop_rule: nearby}");
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("'nearby' is not one of: depth, position"), std::string::npos)
        << e.what();
  }
}

TEST(Worker, MaxTurnsInPlaceBreaksARunOfTurnsOnTheSpotWithAForwardMove) {
  EXPECT_EQ(actions("{epsilon: 0, max_turns_in_place: 3}", "{x: 10, y: 110}"), "LLLFLLLFLLLF");
  EXPECT_EQ(actions("{epsilon: 0, max_turns_in_place: 3}", "{x: 150, y: 110}"), "RRRFRRRFRRRF");
  // Turn-then-forward pairs are not turns on the spot: nothing to break.
  EXPECT_EQ(actions("{epsilon: 0, max_turns_in_place: 1}", "{x: 10, y: 30}"), "LFLFLFLFLFLF");
  // The bottom-middle cell's random turns count too.
  const std::string idle = actions("{epsilon: 0, max_turns_in_place: 2}", "{x: 80, y: 110}");
  EXPECT_EQ(idle.size(), 12u);
  for (std::size_t i = 0; i < idle.size(); ++i) EXPECT_EQ(idle[i] == 'F', i % 3 == 2) << idle;
  // Off by default.
  EXPECT_EQ(actions("{epsilon: 0}", "{x: 10, y: 110}"), "LLLLLLLLLLLL");
}

TEST(Worker, KeepTurnDirectionHoldsARunOfTurnsOnTheSpotToItsFirstDirection) {
  const std::string dither = "{x: 10, x2: 150, y: 110}";  // lower left, lower right, lower left, ...
  EXPECT_EQ(actions("{epsilon: 0}", dither), "LLRRLLRRLLRR");
  EXPECT_EQ(actions("{epsilon: 0, keep_turn_direction: true}", dither), "LLLLLLLLLLLL");
  // With the turn limit: four turns one way, then a forward move ends the run and the next run
  // takes the direction of the waypoint it starts on (tick 10: the sixth waypoint, lower right).
  EXPECT_EQ(actions("{epsilon: 0, keep_turn_direction: true, max_turns_in_place: 4}", dither), "LLLLFLLLLFRR");
}

TEST(Worker, DitheringTurnsAFullCircleInsteadThenPausesBeforeTheNext) {
  // Lower left, lower right, ...: LLRRLLRR. A window of 8 actions, all turns on the spot (at least
  // 3 each way), dithers at tick 7, so ticks 8-10 turn the circle of 3 (left: neither way has more).
  // Then 2 actions of pause, while the window fills again: it dithers at tick 18, and the second
  // circle begins at tick 19.
  const std::string look = "{epsilon: 0, look_around_window: 8, look_around_turns: 8, look_around_circle: 3, "
                           "look_around_pause: 2}";
  const std::string dither = "{x: 10, x2: 150, y: 110}";
  EXPECT_EQ(actions("{epsilon: 0}", dither, "{}", 20), "LLRRLLRRLLRRLLRRLLRR");
  EXPECT_EQ(actions(look, dither, "{}", 20), "LLRRLLRRLLLRLLRRLLRL");
  EXPECT_EQ(run_worker(look, dither, "{}", 20).numbers.at("look_arounds"), 2);
  // Turning one way is not dithering, nor is walking.
  EXPECT_EQ(actions(look, "{x: 10, y: 110}", "{}", 20), std::string(20, 'L'));
  EXPECT_EQ(run_worker(look, "{x: 10, y: 110}", "{}", 20).numbers.at("look_arounds"), 0);
  EXPECT_EQ(actions(look, "{x: 80, y: 30}", "{}", 20), std::string(20, 'F'));
}

TEST(Worker, SeeingTheGoalEndsALookAroundAndTheStopRuleStillStops) {
  const std::string look = "{epsilon: 0, stop_rule: position, look_around_window: 8, look_around_turns: 8, "
                           "look_around_circle: 3, look_around_pause: 2}";
  const std::string dither = "{x: 150, x2: 10, y: 110}";  // RRLLRRLL: the circle (tick 8 on) turns left
  EXPECT_EQ(actions(look, dither), "RRLLRRLLLLLL");
  // Seen (not located) at tick 9: the circle ends and the waypoint of tick 8 (lower right) is followed.
  EXPECT_EQ(actions(look, dither, "{seen_from: 9}"), "RRLLRRLLLRLL");
  // Located within the radius at tick 9: stop, in the middle of the circle.
  EXPECT_EQ(actions(look, dither, "{seen_from: 9, ahead: 0.3}"), "RRLLRRLLLS");
}

TEST(Worker, LookAroundFirstTurnsTheCircleBeforeFollowingTheWaypoints) {
  const std::string first = "{epsilon: 0, stop_rule: position, look_around_first: true, look_around_circle: 4}";
  EXPECT_EQ(actions(first, "{x: 80, y: 30}"), "LLLLFFFFFFFF");
  EXPECT_EQ(run_worker(first, "{x: 80, y: 30}", "{}", 12).numbers.at("look_arounds"), 1);
  // The goal seen at tick 2 ends it; located within the radius at tick 2, the agent stops there.
  EXPECT_EQ(actions(first, "{x: 80, y: 30}", "{seen_from: 2}"), "LLFFFFFFFFFF");
  EXPECT_EQ(actions(first, "{x: 80, y: 30}", "{seen_from: 2, ahead: 0.3}"), "LLS");
  // Each episode begins with its own circle: the executor resets the worker between episodes.
  EXPECT_EQ(actions("{epsilon: 0, look_around_first: true, look_around_circle: 30}", "{x: 80, y: 30}"),
            std::string(12, 'L'));
}

TEST(Worker, LookAroundEveryTurnsTheCircleAfterSoManyForwardMoves) {
  const std::string every = "{epsilon: 0, stop_rule: position, look_around_every: 3, look_around_circle: 2}";
  // Three forward moves, a circle of two, three more, ...
  EXPECT_EQ(actions(every, "{x: 80, y: 30}"), "FFFLLFFFLLFF");
  EXPECT_EQ(run_worker(every, "{x: 80, y: 30}", "{}", 12).numbers.at("look_arounds"), 2);
  // Turns on the spot are not forward moves; turn-then-forward pairs count their forward half.
  EXPECT_EQ(actions(every, "{x: 10, y: 110}"), std::string(12, 'L'));
  EXPECT_EQ(actions(every, "{x: 150, y: 30}"), "RFRFRFLLRFRF");
  // With the start circle, the count begins when that circle ends; seeing the goal ends a circle.
  EXPECT_EQ(actions("{epsilon: 0, look_around_first: true, look_around_every: 2, look_around_circle: 2}",
                    "{x: 80, y: 30}"),
            "LLFFLLFFLLFF");
  EXPECT_EQ(actions(every, "{x: 80, y: 30}", "{seen_from: 4}"), "FFFLFFFFFFFF");
  // And none begins while the goal is in view: only the circle of tick 2 was started.
  EXPECT_EQ(run_worker(every, "{x: 80, y: 30}", "{seen_from: 4}", 12).numbers.at("look_arounds"), 1);
}

TEST(Worker, LookAroundTurnsCannotExceedItsWindow) {
  try {
    actions("{look_around_window: 4, look_around_turns: 6}");
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("look_around_turns (6) cannot exceed look_around_window (4)"),
              std::string::npos)
        << e.what();
  }
}

TEST(Worker, EpsilonOneActsAtRandomAndTheBottomMiddleCellTurns) {
  const std::string random = actions("{epsilon: 1}", "{x: 80, y: 30}");
  EXPECT_EQ(random.find('S'), std::string::npos);
  EXPECT_NE(random, std::string(12, 'F'));
  const std::string idle = actions("{epsilon: 0}", "{x: 80, y: 110}");
  EXPECT_EQ(idle.find_first_not_of("LR"), std::string::npos) << idle;
  EXPECT_EQ(actions("{epsilon: 1}", "{x: 80, y: 30}"), random) << "a seed fixes the random actions";
}

}  // namespace
