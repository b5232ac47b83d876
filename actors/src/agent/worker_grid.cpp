#include "feudalnav/actors/agent/worker_grid.hpp"

namespace fn::agent {

int grid_choice(float x, float y, int width, int height) {
  const bool top = y < kGridBottomLine * float(height);
  const int column = x < kGridLeftLine * float(width) ? 0 : x < kGridRightLine * float(width) ? 1 : 2;
  if (top) return column;
  return column == 0 ? 3 : column == 2 ? 4 : -1;
}

std::vector<std::uint8_t> choice_actions(int choice) {
  switch (choice) {
    case 0: return {kTurnLeft, kForward};
    case 1: return {kForward};
    case 2: return {kTurnRight, kForward};
    case 3: return {kTurnLeft};
    case 4: return {kTurnRight};
    default: return {};
  }
}

std::vector<std::uint8_t> grid_actions(float x, float y, int width, int height) {
  return choice_actions(grid_choice(x, y, width, height));
}

}  // namespace fn::agent
