// Greedy shortest-path follower, like Habitat's ShortestPathFollower: it uses
// the agent's own discrete actions and a geodesic field to the goal. Each step
// it aims at a look-ahead point on the steepest-descent path (the farthest
// point up to `lookahead` metres along it that is in straight-line sight),
// turns toward it while the heading error exceeds half a turn, else moves
// forward; it calls stop once the geodesic distance is below `goal_radius`
// (habitat-sim's GreedyGeodesicFollower: geodesic < goal radius). A follower that
// turns on the spot for more than two full circles gives up (not reached).
#pragma once

#include <deque>
#include <vector>

#include "feudalnav/sim/agent.hpp"
#include "feudalnav/sim/geodesic.hpp"

namespace fn::sim {

struct FollowerConfig {
  float goal_radius = 0.25f;  ///< stop when the geodesic distance to the goal is below this
  int max_actions = 500;      ///< give up after this many actions (stop included)
  float lookahead = 1.0f;     ///< metres along the descent path to aim at
  AgentConfig agent;          ///< action magnitudes and collision mode (noise is ignored)
};

struct FollowerResult {
  bool reached = false;             ///< ended with stop closer than goal_radius
  std::vector<Action> actions;      ///< including the final stop when reached
  std::vector<AgentState> poses;    ///< poses[0] = start, poses[k] = after actions[k-1]
};

/// True when the straight segment a -> b (world x, z) stays on navigable cells.
bool line_of_sight(const NavGrid& grid, const Eigen::Vector2f& a, const Eigen::Vector2f& b);

/// The look-ahead point (world x, z) the follower aims at from p: the farthest
/// point up to `lookahead` metres along the field's steepest-descent path that
/// is in straight-line sight of p.
Eigen::Vector2f aim_point(const GeodesicField& to_goal, const Eigen::Vector3f& p, float lookahead);

/// The next action toward the field's goal from `state` (stop when arrived or
/// when the goal is unreachable).
Action next_action(const GeodesicField& to_goal, const AgentState& state, const FollowerConfig& config = {});

/// The follower one action at a time, exactly as follow_shortest_path takes
/// them: it keeps the rest of a "k turns + forward" recovery and replans only
/// when that is used up or the agent is not where the plan put it (actuation
/// noise, a collision, another agent's actions). next_action alone replans
/// every step and can swing between left and right at a corner for ever; an
/// oracle built on this reaches every goal that follow_shortest_path reached
/// (the check gen-episodes makes of each episode it keeps).
class ShortestPathPlanner {
 public:
  explicit ShortestPathPlanner(const FollowerConfig& config = {});
  /// Forgets the plan (a new episode).
  void reset();
  /// The action to take from `state` toward the field's goal.
  Action next(const GeodesicField& to_goal, const AgentState& state);

 private:
  FollowerConfig config_;
  std::deque<Action> plan_;  ///< what is left of the current plan
  AgentState expected_;      ///< where the last action returned should leave the agent
  bool have_expected_ = false;
};

/// Walks from `start` to the field's goal with next_action until stop or max_actions.
FollowerResult follow_shortest_path(const GeodesicField& to_goal, const AgentState& start,
                                    const FollowerConfig& config = {});

}  // namespace fn::sim
