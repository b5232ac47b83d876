// The mid-level managers' goal override (paper, "Mid-level manager"): when the
// goal matcher sees the goal this tick (confidence > beta), the matched
// keypoints' mean replaces the manager's own waypoint. When the matcher also
// located the goal camera (GoalMatcher.locate), the pixel aimed at the goal
// position replaces it instead: the keypoints' mean points at what the goal
// image looks at, which lies beyond the goal. With a steer confidence (off by
// default) a glimpse of the goal, a match below beta but at least that
// confident, also replaces the waypoint by the keypoints' mean: an agent that
// heads for a far goal it glimpses sees it better as it nears (docs/AGENT.md).
#pragma once

#include "feudalnav/actors/nav_messages.hpp"

namespace fn::agent {

/// Fills `w` with the goal's pixel and returns true when `match` is from
/// `tick` and sees the goal, or glimpses it with at least `steer_confidence`
/// (when > 0); leaves `w` alone otherwise.
inline bool goal_override(const fn_GoalMatch* match, std::uint32_t tick, fn_Waypoint& w,
                          double steer_confidence = 0) {
  if (!match || match->stamp.tick != tick || match->inliers == 0) return false;
  const bool glimpsed = steer_confidence > 0 && match->confidence >= steer_confidence;
  if (!match->seen && !glimpsed) return false;
  w.x = match->located ? match->aim_x : match->x;
  w.y = match->located ? match->aim_y : match->y;
  w.source = 1;
  return true;
}

}  // namespace fn::agent
