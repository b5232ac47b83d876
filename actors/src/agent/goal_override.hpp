// The mid-level managers' goal override (paper, "Mid-level manager"): when the
// goal matcher sees the goal this tick (confidence > beta), the matched
// keypoints' mean replaces the manager's own waypoint.
#pragma once

#include "feudalnav/actors/nav_messages.hpp"

namespace fn::agent {

/// Fills `w` with the goal's pixel and returns true when `match` is from
/// `tick` and sees the goal; leaves `w` alone otherwise.
inline bool goal_override(const fn_GoalMatch* match, std::uint32_t tick, fn_Waypoint& w) {
  if (!match || match->stamp.tick != tick || !match->seen || match->inliers == 0) return false;
  w.x = match->x;
  w.y = match->y;
  w.source = 1;
  return true;
}

}  // namespace fn::agent
