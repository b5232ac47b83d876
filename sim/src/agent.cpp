// Agent motion with collisions on the navigation grid (slide, stop at contact, or cancel).
#include "feudalnav/sim/agent.hpp"

#include <algorithm>
#include <cmath>

namespace fn::sim {

namespace {
constexpr float kPi = 3.14159265358979323846f;
float deg2rad(float d) { return d * kPi / 180.0f; }
}  // namespace

const char* action_name(Action a) {
  switch (a) {
    case Action::stop: return "stop";
    case Action::move_forward: return "move_forward";
    case Action::turn_left: return "turn_left";
    case Action::turn_right: return "turn_right";
  }
  return "unknown";
}

std::optional<Action> action_from_name(const std::string& name) {
  if (name == "stop") return Action::stop;
  if (name == "move_forward") return Action::move_forward;
  if (name == "turn_left") return Action::turn_left;
  if (name == "turn_right") return Action::turn_right;
  return std::nullopt;
}

float wrap_angle(float a) {
  if (!std::isfinite(a)) return 0.0f;
  a = std::fmod(a, 2 * kPi);
  if (a <= -kPi) a += 2 * kPi;
  if (a > kPi) a -= 2 * kPi;
  return a;
}

StepResult step(const NavGrid& grid, const AgentState& state, Action action, const AgentConfig& cfg,
                std::mt19937_64* rng) {
  StepResult r;
  r.state = state;
  const bool noisy = rng && (cfg.noise_forward_std > 0 || cfg.noise_lateral_std > 0 || cfg.noise_turn_std_deg > 0);
  auto gauss = [&](float sd) {
    if (!noisy || !(sd > 0)) return 0.0f;
    return std::normal_distribution<float>(0.0f, sd)(*rng);
  };
  const float turn = deg2rad(cfg.turn_angle_deg);
  switch (action) {
    case Action::stop: return r;
    case Action::turn_left: r.state.yaw = wrap_angle(state.yaw + turn + deg2rad(gauss(cfg.noise_turn_std_deg))); return r;
    case Action::turn_right: r.state.yaw = wrap_angle(state.yaw - turn + deg2rad(gauss(cfg.noise_turn_std_deg))); return r;
    case Action::move_forward: break;
  }
  const Eigen::Vector3f f = yaw_forward(state.yaw);
  const Eigen::Vector2f fwd(f.x(), f.z()), left(-f.z(), f.x());
  const float along = std::max(0.0f, cfg.forward_step + gauss(cfg.noise_forward_std));
  const float across = gauss(cfg.noise_lateral_std);
  const Eigen::Vector2f motion = along * fwd + across * left;
  r.state.yaw = wrap_angle(state.yaw + deg2rad(gauss(cfg.noise_turn_std_deg)));
  const float len = motion.norm();
  Eigen::Vector2f p(state.position.x(), state.position.z());
  if (len > 0 && grid.is_navigable(p.x(), p.y())) {
    const Eigen::Vector2f dir = motion / len;
    const float sub = 0.5f * grid.cell_size();
    const int nsub = std::max(1, static_cast<int>(std::ceil(len / sub)));
    const Eigen::Vector2f delta = motion / static_cast<float>(nsub);
    const Eigen::Vector2f start = p;
    for (int s = 0; s < nsub; ++s) {
      const Eigen::Vector2f c = p + delta;
      if (grid.is_navigable(c.x(), c.y())) {
        p = c;
        continue;
      }
      r.collided = true;
      if (cfg.collision == CollisionMode::Cancel) {
        p = start;
        break;
      }
      if (cfg.collision == CollisionMode::Stop) {
        // habitat-sim without sliding: the straight move ends where it meets the navmesh boundary.
        // Bisect the blocked sub-step for the last free point (to ~1/64 of a sub-step).
        float lo = 0.0f, hi = 1.0f;
        for (int it = 0; it < 6; ++it) {
          const float mid = 0.5f * (lo + hi);
          const Eigen::Vector2f q = p + mid * delta;
          (grid.is_navigable(q.x(), q.y()) ? lo : hi) = mid;
        }
        p += lo * delta;
        break;
      }
      // Slide: keep the component of the sub-step along the obstacle.
      const Eigen::Vector2f cx = p + Eigen::Vector2f(delta.x(), 0), cz = p + Eigen::Vector2f(0, delta.y());
      const bool okx = std::abs(delta.x()) > 1e-7f && grid.is_navigable(cx.x(), cx.y());
      const bool okz = std::abs(delta.y()) > 1e-7f && grid.is_navigable(cz.x(), cz.y());
      const float gx = okx ? (cx - p).dot(dir) : -1.0f, gz = okz ? (cz - p).dot(dir) : -1.0f;
      if (gx <= 1e-7f && gz <= 1e-7f) break;
      p = gx >= gz ? cx : cz;
    }
    r.distance_moved = (p - start).norm();
  } else if (len > 0) {
    r.collided = true;  // started off the grid: refuse to move
  }
  r.state.position = Eigen::Vector3f(p.x(), grid.is_navigable(p.x(), p.y()) ? grid.floor_height(p.x(), p.y())
                                                                            : state.position.y(), p.y());
  return r;
}

Agent::Agent(const NavGrid& grid, AgentState start, AgentConfig config, std::uint64_t seed)
    : grid_(&grid), state_(start), config_(config), rng_(seed) {}

StepResult Agent::act(Action a) {
  StepResult r = step(*grid_, state_, a, config_, &rng_);
  state_ = r.state;
  return r;
}

}  // namespace fn::sim
