// An MP4 of an episode (OpenCV VideoWriter, 'mp4v'): each frame shows the
// agent's observation (with the goal image inset, when given) beside the
// top-down map with the trajectory so far, the agent and the goal.
#pragma once

#include <memory>
#include <string>

#include "feudalnav/sim/agent.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/topdown.hpp"

namespace fn::sim {

struct VideoConfig {
  double fps = 8.0;
  float pixels_per_meter = 40.0f;  ///< map scale before it is fitted to the frame height
  int frame_height = 480;          ///< observation and map are scaled to this height
};

class EpisodeVideoWriter {
 public:
  /// Opens `path` for writing; throws std::runtime_error naming the file if OpenCV cannot.
  EpisodeVideoWriter(const std::string& path, const NavGrid& grid, const VideoConfig& config = {});
  ~EpisodeVideoWriter();
  EpisodeVideoWriter(const EpisodeVideoWriter&) = delete;
  EpisodeVideoWriter& operator=(const EpisodeVideoWriter&) = delete;

  void set_goal(const Eigen::Vector3f& goal_position, const Image8* goal_image = nullptr);
  /// Appends one frame: the observation at `pose`; the pose joins the drawn trajectory.
  void add_frame(const Image8& observation, const AgentState& pose);
  /// Finishes the file (also done by the destructor).
  void close();
  int frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fn::sim
