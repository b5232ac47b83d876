// The scripted demonstrator: plays the paper's teleoperators on a generated
// house. Like them it tries to visit as many rooms as it can within the
// action budget, and it clicks where a person would: at the far end of the
// walkable stretch toward the next room (a doorway, the end of a hallway,
// the way around an obstacle), or at the screen's lower left/right to turn on
// the spot when the way on is behind it. The worker grid turns each click into
// actions, exactly as in the teleoperation tool. On entering a room for the
// first time it marks a landmark (a right click) on what it sees of the room.
//
// It may use privileged maps (rooms, the navigation grid, geodesic fields) to
// choose where to go: a demonstrator is not the agent. What it records is
// what a person's session records: observations, clicks, actions, poses.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "feudalnav/sim/renderer.hpp"

#include "feudalnav/learning/lavn.hpp"

namespace fn::learning {

struct DemonstratorConfig {
  int max_actions = 500;            ///< the paper's budget per trajectory
  int width = 640, height = 480;    ///< the agent's camera (the paper's 640 x 480, 120 deg)
  double hfov_deg = 120;
  float lookahead = 3.0f;           ///< metres along the way on that a click may reach
  float min_click_distance = 1.25f; ///< a person clicks at least this far ahead on the floor
  float turn_in_place_deg = 55.0f;  ///< beyond this heading error the click turns on the spot
  float click_jitter_px = 10.0f;    ///< a person's imprecision (Gaussian sd), kept inside the cell
  float room_margin = 0.6f;         ///< metres inside a room's footprint that count as "in the room"
  float visit_radius = 1.5f;        ///< a room is visited once the demonstrator is this close to its middle
  int jpeg_quality = 90;
  /// DART-style disturbances: the probability that a click's actions are replaced by another
  /// cell's, chosen at random, while the frame keeps the demonstrator's click. The
  /// trajectory then visits states off the demonstrator's own path (turned the wrong
  /// way, facing a wall) labelled with how it would recover: what a WayNet driving
  /// the agent meets and the clean demonstrations never show. The recorded actions
  /// are those executed, so such data is for WayNet, not behaviour cloning.
  double action_noise = 0;
  /// DAgger's beta: with a learner (demonstrate()'s `learner`), the probability that a
  /// frame's executed actions are the demonstrator's; otherwise they are the learner's
  /// click's. Every frame keeps the demonstrator's click as its label either way.
  double expert_share = 1;
  /// DAgger: once the learner's frames have left the agent where it was (turned on
  /// the spot, or walked into a wall) this many times in a row, the demonstrator
  /// drives until the agent moves forward again (0: never).
  /// A learner that spins otherwise fills a round with frames of one place,
  /// all labelled "turn", and the next WayNet learns to turn more.
  int takeover_after_spins = 0;
};

/// DAgger's learner: the click (pixels) of the network being trained on one
/// observation, given every frame of a trajectory in order.
using LearnerClick = std::function<std::pair<float, float>(const sim::RgbdFrame&)>;

struct DemonstrationSummary {
  int frames = 0, actions = 0;
  int rooms = 0;          ///< rooms reachable from the start
  int rooms_visited = 0;
  float path_length = 0;  ///< metres walked
  int learner_frames = 0; ///< frames whose actions were the learner's (DAgger)
  int takeovers = 0;      ///< times the demonstrator took over from a spinning learner
};

/// Records one trajectory on `scene_spec` (a generated house, "gen:train/7")
/// into `dir` (a traj_<SCENE> directory): images as it goes, then
/// worker_graph.json last, so a directory without it is an interrupted
/// trajectory. `seed` fixes the start, the route choices and the jitter, and
/// with a `learner` which frames it drives (config.expert_share).
DemonstrationSummary demonstrate(const std::string& scene_spec, const std::string& dir, std::uint64_t seed,
                                 const DemonstratorConfig& config = {}, const LearnerClick& learner = {});

}  // namespace fn::learning
