#include "feudalnav/actors/nav_messages.hpp"

#include <cmath>
#include <cstdio>

#include "feudalnav/framework/idl_schema.hpp"

extern const char feudalnav_nav_idl_text[];  // generated from idl/nav.idl

namespace fn {

// The schema that MCAP files and Foxglove clients read these types with.
[[maybe_unused]] static const bool kNavIdlRegistered = register_idl_text("nav.idl", feudalnav_nav_idl_text);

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

std::string validate_goal_match(const void* sample) {
  const auto* m = static_cast<const fn_GoalMatch*>(sample);
  if (!(m->confidence >= 0.0f && m->confidence <= 1.0f)) return "confidence outside [0, 1]";
  if (!std::isfinite(m->x) || !std::isfinite(m->y) || !(m->depth >= 0.0f) || !std::isfinite(m->depth))
    return "non-finite or negative match pixel or depth";
  if (!std::isfinite(m->goal_forward) || !std::isfinite(m->goal_right) || !std::isfinite(m->aim_x) ||
      !std::isfinite(m->aim_y))
    return "non-finite goal position or aim pixel";
  if (m->located && !m->seen) return "goal located but not seen";
  if (!(m->view_similarity >= -1.0f && m->view_similarity <= 1.0f)) return "view similarity outside [-1, 1]";
  return "";
}

std::string summarize_goal_match(const void* sample) {
  const auto* m = static_cast<const fn_GoalMatch*>(sample);
  char buf[200];
  int n = std::snprintf(buf, sizeof buf, "confidence %.2f%s, %u inliers at (%.0f, %.0f), depth %.2f m", m->confidence,
                        m->seen ? " (seen)" : "", m->inliers, m->x, m->y, m->depth);
  if (m->located && n > 0 && std::size_t(n) < sizeof buf)
    n += std::snprintf(buf + n, sizeof buf - std::size_t(n), "; goal %.2f m ahead, %.2f m right", m->goal_forward,
                       m->goal_right);
  if (m->view_similarity != 0 && n > 0 && std::size_t(n) < sizeof buf)
    std::snprintf(buf + n, sizeof buf - std::size_t(n), "; view %.2f%s", m->view_similarity,
                  m->view_near ? " (near)" : "");
  return buf;
}

std::string validate_waypoint(const void* sample) {
  const auto* w = static_cast<const fn_Waypoint*>(sample);
  if (!std::isfinite(w->x) || !std::isfinite(w->y)) return "non-finite waypoint";
  if (w->source > 1) return "unknown waypoint source " + std::to_string(w->source);
  return "";
}

std::string summarize_waypoint(const void* sample) {
  const auto* w = static_cast<const fn_Waypoint*>(sample);
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.0f, %.0f) from %s", w->x, w->y, w->source == 1 ? "the goal" : "the manager");
  return buf;
}

void register_nav_messages() {
  message_type<fn_Action>();
  message_type<fn_GroundTruth>();
  message_type<fn_GoalMatch>();
  message_type<fn_Waypoint>();
}

namespace {
// Known by name from the start in every program that links the actors: a Python actor's ports
// name their types before any C++ actor has used them.
const bool nav_messages_registered = (register_nav_messages(), true);
}  // namespace

}  // namespace fn
