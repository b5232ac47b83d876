// Top-down maps (trajectory, start, goal) and MP4s of benchmark episodes,
// drawn after the episodes ran from the poses that the TrajectoryLog actor
// reported (saved as OUT/trajectories/GRAPH/episode-I.txt).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/image.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/renderer.hpp"

namespace fn {
struct GraphSpec;
}

namespace fn::eval {

/// The grid configuration a graph's simulator builds (its ImageGoalSim's floor_band and
/// walkable parameters), so that its maps are drawn on the grid its episodes were judged on.
sim::NavGridConfig sim_grid_config(const GraphSpec& g);

/// Parses TrajectoryLog's text ("x y z yaw;x y z yaw..."); throws on a malformed pose.
std::vector<sim::Pose> parse_trajectory(const std::string& text);

class EpisodeDrawer {
 public:
  EpisodeDrawer(float pixels_per_meter, int video_width, int video_height);
  ~EpisodeDrawer();
  /// The top-down map of `episode` with the poses as its trajectory (PNG), on the grid the
  /// simulator built with `grid` (its floor band and walkable surface; see sim_grid_config).
  void map(const sim::Episode& episode, const std::vector<sim::Pose>& poses, const std::string& png,
           const sim::NavGridConfig& grid = {});
  /// The same map as an image, with a trajectory of positions (the monitor page).
  sim::Image8 map_image(const sim::Episode& episode, const std::vector<Eigen::Vector3f>& trajectory,
                        const sim::NavGridConfig& grid = {});
  /// The episode's MP4: each pose's view beside the map so far.
  void video(const sim::Episode& episode, const std::vector<sim::Pose>& poses, const std::string& mp4,
             const sim::NavGridConfig& grid = {});
  /// The episode's goal image as the agents see it (the task's 640 x 480, 120 degree camera;
  /// PNG), so that a person can judge whether the goal can be recognised at all.
  void goal(const sim::Episode& episode, const std::string& png);

 private:
  struct Scene;
  Scene& scene(const std::string& scene_id);
  /// The grid of the episode's storey in its scene, built with `config`.
  const sim::NavGrid& grid_of(const sim::Episode& episode, const sim::NavGridConfig& config);
  float pixels_per_meter_;
  int video_width_, video_height_;
  std::map<std::string, std::unique_ptr<Scene>> scenes_;
};

}  // namespace fn::eval
