// The agent's body: pose, discrete actions and motion on a NavGrid.
// Habitat's conventions: Y is up, yaw is a rotation about +Y, yaw 0 looks down
// -Z and yaw +90 deg looks toward -X; quaternions are [x, y, z, w].
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>
#include <string>

#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/renderer.hpp"

namespace fn::sim {

/// Habitat's discrete action ids (STOP 0, MOVE_FORWARD 1, TURN_LEFT 2, TURN_RIGHT 3).
enum class Action : std::uint8_t { stop = 0, move_forward = 1, turn_left = 2, turn_right = 3 };

/// "stop", "move_forward", "turn_left", "turn_right".
const char* action_name(Action a);
/// Inverse of action_name; nullopt for anything else.
std::optional<Action> action_from_name(const std::string& name);

struct AgentState {
  Eigen::Vector3f position{0, 0, 0};  ///< on the floor (y = floor height)
  float yaw = 0.0f;                   ///< radians about +Y
};

/// Angle wrapped to (-pi, pi].
float wrap_angle(float radians);
// yaw_to_quaternion, quaternion_to_yaw and yaw_forward (the unit vector a yaw
// looks along) are shared with the renderer and declared in renderer.hpp.

/// What happens when a forward step would leave the navigable area.
enum class CollisionMode : std::uint8_t {
  Slide,   ///< move along the obstacle like Habitat's default (allow_sliding = true)
  Stop,    ///< move straight until the obstacle and stop there, like Habitat with allow_sliding = false
           ///< (habitat-sim's try_step_no_sliding: Detour's moveAlongSurface without the slide)
  Cancel,  ///< do not move at all for a step that would collide (not a Habitat mode: habitat-lab
           ///< issue 556, "not something we currently support")
};

struct AgentConfig {
  float forward_step = 0.25f;      ///< metres per move_forward
  float turn_angle_deg = 15.0f;    ///< degrees per turn_left / turn_right
  CollisionMode collision = CollisionMode::Slide;
  // Optional Gaussian actuation noise (all 0 = noise-free, deterministic).
  float noise_forward_std = 0.0f;   ///< metres, along the heading, on move_forward
  float noise_lateral_std = 0.0f;   ///< metres, across the heading, on move_forward
  float noise_turn_std_deg = 0.0f;  ///< degrees, on every action that moves or turns
};

struct StepResult {
  AgentState state;
  bool collided = false;       ///< the motion was shortened or deflected by an obstacle
  float distance_moved = 0.0f; ///< metres travelled on the floor in this step
};

/// One action from `state`. Turning never moves; move_forward never leaves the
/// navigable area (it is traced in sub-steps of half a cell). `rng` is used only
/// when the config has noise; pass nullptr for noise-free motion.
StepResult step(const NavGrid& grid, const AgentState& state, Action action, const AgentConfig& config,
                std::mt19937_64* rng = nullptr);

/// An agent bound to a grid, with its own seeded noise generator.
class Agent {
 public:
  Agent(const NavGrid& grid, AgentState start, AgentConfig config = {}, std::uint64_t seed = 0);
  StepResult act(Action a);
  const AgentState& state() const { return state_; }
  void reset(const AgentState& s) { state_ = s; }
  const AgentConfig& config() const { return config_; }

 private:
  const NavGrid* grid_;
  AgentState state_;
  AgentConfig config_;
  std::mt19937_64 rng_;
};

}  // namespace fn::sim
