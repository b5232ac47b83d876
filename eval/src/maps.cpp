#include "feudalnav/eval/maps.hpp"

#include <sstream>
#include <stdexcept>

#include "feudalnav/framework/graph.hpp"
#include "feudalnav/sim/floors.hpp"
#include "feudalnav/sim/image_io.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/scene_io.hpp"
#include "feudalnav/sim/topdown.hpp"
#include "feudalnav/sim/video.hpp"

namespace fn::eval {

sim::NavGridConfig sim_grid_config(const GraphSpec& g) {
  sim::NavGridConfig cfg;
  for (const auto& a : g.actors) {
    if (a.type != "ImageGoalSim") continue;
    if (const auto band = a.params.find("floor_band"); band != a.params.end() && !band->second.is_list) {
      const double b = std::stod(band->second.scalar);  // validated by the graph's load
      if (b > 0) cfg.floor_band = float(b), cfg.band_every_storey = true;
    }
    if (const auto w = a.params.find("walkable"); w != a.params.end() && !w->second.is_list)
      cfg.surface = sim::parse_walkable_surface(w->second.scalar);
  }
  return cfg;
}

std::vector<sim::Pose> parse_trajectory(const std::string& text) {
  std::vector<sim::Pose> poses;
  std::stringstream all(text);
  for (std::string item; std::getline(all, item, ';');) {
    std::istringstream in(item);
    sim::Pose p;
    if (!(in >> p.position.x() >> p.position.y() >> p.position.z() >> p.yaw))
      throw std::runtime_error("malformed trajectory pose '" + item + "'");
    poses.push_back(p);
  }
  return poses;
}

/// A scene's navigation grid (as the simulator builds it) and a renderer for videos.
struct EpisodeDrawer::Scene {
  std::shared_ptr<const sim::RayScene> rays;
  /// One per storey, as the simulator's, for each grid configuration the graphs' simulators use.
  std::map<std::string, std::unique_ptr<sim::FloorGrids>> grids;
  std::unique_ptr<sim::Renderer> renderer;
  std::unique_ptr<sim::Renderer> goal_renderer;  ///< at the task's camera, made on first use
};

EpisodeDrawer::EpisodeDrawer(float pixels_per_meter, int video_width, int video_height)
    : pixels_per_meter_(pixels_per_meter), video_width_(video_width), video_height_(video_height) {}

EpisodeDrawer::~EpisodeDrawer() = default;

EpisodeDrawer::Scene& EpisodeDrawer::scene(const std::string& scene_id) {
  auto& s = scenes_[scene_id];
  if (!s) {
    s = std::make_unique<Scene>();
    s->rays = std::make_shared<const sim::RayScene>(sim::load_scene(sim::scene_spec_for(scene_id)));
    sim::CameraConfig cam;
    cam.width = video_width_;
    cam.height = video_height_;
    s->renderer = std::make_unique<sim::Renderer>(s->rays, cam);
  }
  return *s;
}

const sim::NavGrid& EpisodeDrawer::grid_of(const sim::Episode& episode, const sim::NavGridConfig& config) {
  Scene& s = scene(episode.scene_id);
  const std::string key = std::string(sim::walkable_surface_name(config.surface)) + "|" +
                          std::to_string(config.floor_band) + "|" + (config.band_every_storey ? "every" : "multi");
  auto& grids = s.grids[key];
  if (!grids) grids = std::make_unique<sim::FloorGrids>(s.rays, config);
  return grids->at(episode.start_position.y());
}

sim::Image8 EpisodeDrawer::map_image(const sim::Episode& episode, const std::vector<Eigen::Vector3f>& trajectory,
                                     const sim::NavGridConfig& grid) {
  sim::TopDownOverlay ov;
  ov.has_start = ov.has_goal = true;
  ov.start = episode.start_position;
  ov.start_yaw = sim::quaternion_to_yaw(episode.start_rotation);
  ov.goal = episode.goal_position;
  ov.trajectory = trajectory;
  return sim::draw_topdown_map(grid_of(episode, grid), ov, pixels_per_meter_);
}

void EpisodeDrawer::map(const sim::Episode& episode, const std::vector<sim::Pose>& poses, const std::string& png,
                        const sim::NavGridConfig& grid) {
  std::vector<Eigen::Vector3f> trajectory;
  for (const auto& p : poses) trajectory.push_back(p.position);
  sim::write_png(png, map_image(episode, trajectory, grid));
}

void EpisodeDrawer::goal(const sim::Episode& episode, const std::string& png) {
  Scene& s = scene(episode.scene_id);
  if (!s.goal_renderer) s.goal_renderer = std::make_unique<sim::Renderer>(s.rays, sim::CameraConfig{});
  sim::write_png(png, sim::frame_rgb(s.goal_renderer->render(
                          sim::Pose{episode.goal_position, sim::quaternion_to_yaw(episode.goal_rotation)})));
}

void EpisodeDrawer::video(const sim::Episode& episode, const std::vector<sim::Pose>& poses, const std::string& mp4,
                          const sim::NavGridConfig& grid) {
  const sim::NavGrid& map_grid = grid_of(episode, grid);
  const Scene& s = scene(episode.scene_id);
  sim::VideoConfig vc;
  vc.pixels_per_meter = pixels_per_meter_;
  vc.frame_height = video_height_;
  sim::EpisodeVideoWriter writer(mp4, map_grid, vc);
  const sim::Image8 goal = sim::frame_rgb(
      s.renderer->render(sim::Pose{episode.goal_position, sim::quaternion_to_yaw(episode.goal_rotation)}));
  writer.set_goal(episode.goal_position, &goal);
  for (const auto& p : poses) writer.add_frame(sim::frame_rgb(s.renderer->render(p)), sim::AgentState{p.position, p.yaw});
  writer.close();
}

}  // namespace fn::eval
