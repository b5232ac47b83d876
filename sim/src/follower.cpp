// Greedy shortest-path follower over a geodesic field.
#include "feudalnav/sim/follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fn::sim {

namespace {
constexpr float kPi = 3.14159265358979323846f;
}  // namespace

bool line_of_sight(const NavGrid& g, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  const float len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5f * g.cell_size()))));
  for (int k = 1; k <= n; ++k) {
    const Eigen::Vector2f p = a + (b - a) * (static_cast<float>(k) / static_cast<float>(n));
    if (!g.is_navigable(p.x(), p.y())) return false;
  }
  return true;
}

Eigen::Vector2f aim_point(const GeodesicField& f, const Eigen::Vector3f& p, float lookahead) {
  const NavGrid& g = f.grid();
  const float h = 0.5f * g.cell_size();
  const Eigen::Vector2f start(p.x(), p.z()), goal(f.goal().x(), f.goal().z());
  Eigen::Vector2f best = start, q = start;
  float travelled = 0.0f;
  const int max_iter = static_cast<int>(lookahead / h) + 1;
  for (int it = 0; it < max_iter; ++it) {
    if ((q - goal).norm() <= h) {
      q = goal;
    } else {
      const Eigen::Vector2f d = f.descent_direction(Eigen::Vector3f(q.x(), p.y(), q.y()));
      if (d.squaredNorm() < 0.5f) break;
      q += h * d;
      travelled += h;
    }
    if (!line_of_sight(g, start, q)) break;
    best = q;
    if (q == goal || travelled >= lookahead) break;
  }
  return best;
}

namespace {

/// The next actions: {stop}, one turn, one forward, or, when a forward step is
/// blocked (a corner), a short recovery: k turns to one side then forward, the
/// k and side that end closest to the goal.
std::vector<Action> plan_actions(const GeodesicField& f, const AgentState& s, const FollowerConfig& cfg) {
  const float d = f.distance(s.position);
  // habitat-sim's GreedyGeodesicFollower stops when the geodesic distance is below the goal radius.
  if (!std::isfinite(d) || d < cfg.goal_radius) return {Action::stop};
  const Eigen::Vector2f here(s.position.x(), s.position.z());
  Eigen::Vector2f target = aim_point(f, s.position, cfg.lookahead);
  if ((target - here).norm() < 1e-4f) target = here + f.descent_direction(s.position);
  const Eigen::Vector2f to = target - here;
  const float desired = std::atan2(-to.x(), -to.y());
  const float err = wrap_angle(desired - s.yaw);
  const float half_turn = 0.5f * cfg.agent.turn_angle_deg * kPi / 180.0f + 1e-3f;
  if (std::abs(err) > half_turn) return {err > 0 ? Action::turn_left : Action::turn_right};
  AgentConfig quiet = cfg.agent;
  quiet.noise_forward_std = quiet.noise_lateral_std = quiet.noise_turn_std_deg = 0.0f;
  const StepResult r = step(f.grid(), s, Action::move_forward, quiet);
  if (f.distance(r.state.position) < d - 1e-3f) return {Action::move_forward};
  float best = std::numeric_limits<float>::infinity();
  std::vector<Action> pick = {err >= 0 ? Action::turn_left : Action::turn_right};
  for (Action a : {Action::turn_left, Action::turn_right}) {
    AgentState t = s;
    for (int k = 1; k <= 4; ++k) {
      t = step(f.grid(), t, a, quiet).state;
      const StepResult m = step(f.grid(), t, Action::move_forward, quiet);
      const float v = f.distance(m.state.position) + 0.01f * static_cast<float>(k);
      if (v < best && f.distance(m.state.position) < d - 1e-3f) {
        best = v;
        pick.assign(static_cast<std::size_t>(k), a);
        pick.push_back(Action::move_forward);
      }
    }
  }
  return pick;
}

}  // namespace

Action next_action(const GeodesicField& f, const AgentState& s, const FollowerConfig& cfg) {
  return plan_actions(f, s, cfg).front();
}

ShortestPathPlanner::ShortestPathPlanner(const FollowerConfig& config) : config_(config) {
  config_.agent.noise_forward_std = config_.agent.noise_lateral_std = config_.agent.noise_turn_std_deg = 0.0f;
}

void ShortestPathPlanner::reset() {
  plan_.clear();
  have_expected_ = false;
}

Action ShortestPathPlanner::next(const GeodesicField& f, const AgentState& s) {
  const bool on_plan = have_expected_ && s.position == expected_.position && s.yaw == expected_.yaw;
  if (!on_plan || plan_.empty()) {
    const std::vector<Action> plan = plan_actions(f, s, config_);
    plan_.assign(plan.begin(), plan.end());
  }
  const Action a = plan_.front();
  plan_.pop_front();
  expected_ = a == Action::stop ? s : step(f.grid(), s, a, config_.agent).state;
  have_expected_ = true;
  return a;
}

FollowerResult follow_shortest_path(const GeodesicField& f, const AgentState& start, const FollowerConfig& cfg) {
  FollowerResult out;
  out.poses.push_back(start);
  AgentConfig quiet = cfg.agent;
  quiet.noise_forward_std = quiet.noise_lateral_std = quiet.noise_turn_std_deg = 0.0f;
  AgentState s = start;
  // The follower is memoryless: once it has turned through more than a full circle twice without
  // moving it can only repeat itself (e.g. a goal radius smaller than a forward step can reach).
  // Give up then instead of spinning to max_actions; the result (not reached) is the same.
  const float turn = std::max(1e-3f, std::abs(cfg.agent.turn_angle_deg));
  const int max_stationary = 2 * static_cast<int>(std::ceil(360.0f / turn)) + 2;
  int stationary = 0;
  while (static_cast<int>(out.actions.size()) < cfg.max_actions) {
    const std::vector<Action> plan = plan_actions(f, s, cfg);
    for (Action a : plan) {
      if (static_cast<int>(out.actions.size()) >= cfg.max_actions) break;
      out.actions.push_back(a);
      if (a == Action::stop) {
        out.reached = f.distance(s.position) < cfg.goal_radius;
        out.poses.push_back(s);
        return out;
      }
      const AgentState before = s;
      s = step(f.grid(), s, a, quiet).state;
      out.poses.push_back(s);
      stationary = s.position == before.position ? stationary + 1 : 0;
      if (stationary > max_stationary) return out;
    }
  }
  return out;
}

}  // namespace fn::sim
