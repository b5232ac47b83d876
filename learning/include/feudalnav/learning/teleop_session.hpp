// A teleoperation session without its window: what `feudalnav teleop` does
// with a person's clicks, so that it can be tested without a display. A left
// click on the observation records the frame and the click and takes the
// worker grid's actions for it (the paper's interface); a right click marks a
// landmark on the current frame; undo returns to the pose before the last
// click; stop ends the trajectory. Images are written as frames are recorded
// and worker_graph.json on save(), in the LAVN layout.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "feudalnav/learning/house_view.hpp"
#include "feudalnav/learning/lavn.hpp"

namespace fn::learning {

class TeleopSession {
 public:
  /// Starts on `scene_spec` at a start drawn from `seed`; writes into `dir`.
  TeleopSession(const std::string& scene_spec, const std::string& dir, std::uint64_t seed, int width = 640,
                int height = 480, int max_actions = 500);

  const sim::RgbdFrame& observation() const { return obs_; }
  const LavnTrajectory& trajectory() const { return t_; }
  /// Landmarks marked on the current frame (recorded with the next click).
  const std::vector<LavnLandmark>& pending_landmarks() const { return pending_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int actions_left() const { return max_actions_ - int(t_.actions.size()); }
  /// True after stop() or once the action budget is spent.
  bool finished() const { return stopped_ || actions_left() <= 0; }

  /// Left click at pixel (x, y): records this frame with the click and acts.
  /// Returns the actions taken (none when finished or for the "no action" cell).
  std::vector<std::string> click(float x, float y);
  /// Right click: a landmark at (x, y) on the current frame (recorded with the next click).
  void landmark(float x, float y);
  /// Takes back the last click (its frame, actions and landmarks). False if there is none.
  bool undo();
  /// Ends the trajectory with the agent's stop action.
  void stop();
  /// Writes worker_graph.json (atomically); may be called more than once.
  void save() const;

 private:
  void render();
  HouseView house_;
  std::string dir_;
  int width_, height_, max_actions_;
  sim::AgentState state_;
  sim::RgbdFrame obs_;
  LavnTrajectory t_;
  std::vector<LavnLandmark> pending_;  ///< landmarks on the current (not yet recorded) frame
  struct Undo {
    sim::AgentState state;
    std::size_t actions, landmarks;
  };
  std::vector<Undo> history_;
  bool stopped_ = false;
};

}  // namespace fn::learning
