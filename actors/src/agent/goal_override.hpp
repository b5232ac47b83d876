// The mid-level managers' goal override (paper, "Mid-level manager"): when the
// goal matcher sees the goal this tick (confidence > beta), the matched
// keypoints' mean replaces the manager's own waypoint. When the matcher also
// located the goal camera (GoalMatcher.locate), the pixel aimed at the goal
// position replaces it instead: the keypoints' mean points at what the goal
// image looks at, which lies beyond the goal.
#pragma once

#include "feudalnav/actors/nav_messages.hpp"

namespace fn::agent {

/// Fills `w` with the goal's pixel and returns true when `match` is from
/// `tick` and sees the goal; leaves `w` alone otherwise.
inline bool goal_override(const fn_GoalMatch* match, std::uint32_t tick, fn_Waypoint& w) {
  if (!match || match->stamp.tick != tick || !match->seen || match->inliers == 0) return false;
  w.x = match->located ? match->aim_x : match->x;
  w.y = match->located ? match->aim_y : match->y;
  w.source = 1;
  return true;
}

}  // namespace fn::agent
