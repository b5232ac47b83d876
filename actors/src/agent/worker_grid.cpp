#include "agent/worker_grid.hpp"

namespace fn::agent {

std::vector<std::uint8_t> grid_actions(float x, float y, int width, int height) {
  const bool top = y < 0.8f * float(height);
  const int column = x < 0.4f * float(width) ? 0 : x < 0.6f * float(width) ? 1 : 2;
  if (top) {
    if (column == 0) return {kTurnLeft, kForward};
    if (column == 1) return {kForward};
    return {kTurnRight, kForward};
  }
  if (column == 0) return {kTurnLeft};
  if (column == 1) return {};
  return {kTurnRight};
}

}  // namespace fn::agent
