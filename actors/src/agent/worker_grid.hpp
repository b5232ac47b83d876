// The paper's worker grid (REFERENCE.md, "Worker grid"): vertical lines at
// 0.4 W and 0.6 W, a horizontal line at 0.8 H. A waypoint's cell gives the
// simulator actions to take:
//
//        left            middle          right
//   top  turn_left, fwd  move_forward    turn_right, fwd
//   bot  turn_left       (none)          turn_right
#pragma once

#include <cstdint>
#include <vector>

namespace fn::agent {

/// Action codes of fn::Action.
enum ActionCode : std::uint8_t { kStop = 0, kForward = 1, kTurnLeft = 2, kTurnRight = 3 };

/// The actions for a waypoint at pixel (x, y) on a width x height observation;
/// empty for the bottom-middle cell ("no action"). Pixels outside the image
/// count as the nearest cell.
std::vector<std::uint8_t> grid_actions(float x, float y, int width, int height);

}  // namespace fn::agent
