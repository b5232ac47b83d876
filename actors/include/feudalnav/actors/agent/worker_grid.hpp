// The paper's worker grid (the paper, "Methods"): vertical lines at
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

/// The grid's lines, as fractions of the observation's width and height
/// (also drawn by the monitor page).
constexpr float kGridLeftLine = 0.4f, kGridRightLine = 0.6f, kGridBottomLine = 0.8f;

/// Action codes of fn::Action.
enum ActionCode : std::uint8_t { kStop = 0, kForward = 1, kTurnLeft = 2, kTurnRight = 3 };

/// The actions for a waypoint at pixel (x, y) on a width x height observation;
/// empty for the bottom-middle cell ("no action"). Pixels outside the image
/// count as the nearest cell.
std::vector<std::uint8_t> grid_actions(float x, float y, int width, int height);

/// The cells as choices (the behaviour-cloning baseline's classes): 0 top
/// left, 1 top middle, 2 top right, 3 bottom left, 4 bottom right; -1 for the
/// bottom middle ("no action").
constexpr int kGridChoices = 5;
int grid_choice(float x, float y, int width, int height);
/// The actions of a choice (grid_actions of that cell).
std::vector<std::uint8_t> choice_actions(int choice);

}  // namespace fn::agent
