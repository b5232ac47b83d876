#include "feudalnav/actors/nav_messages.hpp"

#include <cmath>
#include <cstdio>

namespace fn {

static const char* kActionNames[] = {"stop", "move_forward", "turn_left", "turn_right"};

std::string validate_action(const void* sample) {
  const auto* a = static_cast<const fn_Action*>(sample);
  return a->code <= 3 ? "" : "unknown action " + std::to_string(a->code);
}

std::string summarize_action(const void* sample) {
  const auto* a = static_cast<const fn_Action*>(sample);
  return a->code <= 3 ? kActionNames[a->code] : "invalid";
}

std::string validate_ground_truth(const void* sample) {
  const auto* g = static_cast<const fn_GroundTruth*>(sample);
  for (double v : {g->position[0], g->position[1], g->position[2], g->yaw, g->goal_position[0], g->goal_position[1],
                   g->goal_position[2], g->path_length})
    if (!std::isfinite(v)) return "non-finite pose or path length";
  if (g->oracle_action > 3) return "unknown oracle action";
  return "";
}

std::string summarize_ground_truth(const void* sample) {
  const auto* g = static_cast<const fn_GroundTruth*>(sample);
  char buf[160];
  std::snprintf(buf, sizeof buf, "at (%.2f, %.2f) yaw %.0f deg, %.2f m to goal, %u actions%s", g->position[0],
                g->position[2], g->yaw * 57.29578, g->euclidean_to_goal, g->actions, g->stopped ? ", stopped" : "");
  return buf;
}

}  // namespace fn
