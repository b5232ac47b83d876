// When an agent stops (docs/AGENT.md, "Stop"), shared by the worker and the
// behaviour-cloning baseline so that both stop alike:
//   "depth"    the paper's: the goal is seen (confidence > beta) and the depth
//              at the matched keypoints' centre is at most `distance` metres;
//   "position" the matcher located the goal camera within `radius` metres.
// Either way the agent also stops when the matcher's second cue, the whole-
// view similarity, says the goal is here (view_near; off unless the matcher's
// view_cue is on).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "feudalnav/actors/nav_messages.hpp"

namespace fn::agent {

struct StopRule {
  std::string rule = "depth";
  double distance = 1.0;  ///< "depth": metres at the matched centre
  double radius = 0.5;    ///< "position": metres from the located goal

  // `rule` is "depth" or "position": the actors' stop_rule parameters are OneOf those words.
  bool stops(const fn_GoalMatch& g) const { return g.view_near || stops_by_keypoints(g); }
  /// The rule's own part, without the view cue.
  bool stops_by_keypoints(const fn_GoalMatch& g) const {
    if (rule == "position") return g.located && std::hypot(double(g.goal_forward), double(g.goal_right)) <= radius;
    return g.seen && g.depth > 0 && g.depth <= distance;
  }
};

}  // namespace fn::agent
