// `feudalnav topdown`: a scene's top-down navigation map as PNG, optionally with
// an episode's start, goal and shortest path (and an MP4 of the follower).
#include <cmath>
#include <iostream>
#include <memory>

#include "args.hpp"
#include "command.hpp"
#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/follower.hpp"
#include "feudalnav/sim/geodesic.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/scene_io.hpp"
#include "feudalnav/sim/topdown.hpp"
#include "feudalnav/sim/video.hpp"

namespace {

int run_topdown(const std::vector<std::string>& argv) {
  return fn::tools::guarded("topdown", [&] {
    fn::tools::Args args("feudalnav topdown [SCENE] --out map.png [options]",
                         "Draws the navigation grid of SCENE (gen:test/3, a .glb/.obj file or a map .yaml) like\n"
                         "Habitat's top-down map: navigable (light blue), too close to obstacles (grey), obstacles\n"
                         "(dark), outside (white). With --episodes FILE --episode ID it adds that episode's start\n"
                         "(green, with heading), goal (red) and the shortest-path follower's trajectory (blue);\n"
                         "--video also writes an MP4 of the follower: the rendered view beside the map.");
    args.positional("SCENE", "scene spec or file (default with --episodes: the episode's scene)", true)
        .option("out", "PNG to write", "topdown.png")
        .option("ppm", "pixels per metre", "40")
        .option("cell", "grid cell size, metres", "0.05")
        .option("radius", "agent radius, metres", "0.1")
        .option("episodes", "an episode file (*.json.gz) to draw one episode of")
        .option("episode", "episode id in --episodes", "0")
        .option("video", "also write an MP4 of the follower walking the episode");
    if (!args.parse(argv)) return 0;
    if (args.has("video") && !args.has("episodes")) throw fn::tools::UsageError("--video needs --episodes");
    if (!args.has("SCENE") && !args.has("episodes")) throw fn::tools::UsageError("missing argument SCENE (see --help)");
    std::vector<fn::sim::Episode> eps;
    const fn::sim::Episode* ep = nullptr;
    if (args.has("episodes")) {
      eps = fn::sim::read_episodes(args.get("episodes"));
      for (const auto& e : eps)
        if (e.episode_id == args.get("episode")) ep = &e;
      if (!ep) throw std::runtime_error(args.get("episodes") + ": no episode with id " + args.get("episode"));
      if (args.has("SCENE") && fn::sim::scene_id_for(args.get("SCENE")) != ep->scene_id)
        throw fn::tools::UsageError("episode " + ep->episode_id + " is in scene " + ep->scene_id + ", not " +
                                    args.get("SCENE") + " (omit SCENE to use the episode's)");
    }
    const std::string spec = args.has("SCENE") ? args.get("SCENE") : fn::sim::scene_spec_for(ep->scene_id);
    auto scene = fn::sim::load_scene(spec);
    auto rays = std::make_shared<const fn::sim::RayScene>(scene);
    fn::sim::NavGridConfig cfg;
    cfg.cell_size = static_cast<float>(args.get_double("cell"));
    cfg.agent_radius = static_cast<float>(args.get_double("radius"));
    const fn::sim::NavGrid grid = fn::sim::NavGrid::build(*rays, cfg);
    fn::sim::TopDownOverlay ov;
    const float ppm = static_cast<float>(args.get_double("ppm"));
    if (ep) {
      ov.has_start = ov.has_goal = true;
      ov.start = ep->start_position;
      ov.start_yaw = fn::sim::quaternion_to_yaw(ep->start_rotation);
      ov.goal = ep->goal_position;
      const fn::sim::GeodesicField field(grid, ep->goal_position);
      const auto path = fn::sim::follow_shortest_path(field, {ep->start_position, ov.start_yaw});
      for (const auto& p : path.poses) ov.trajectory.push_back(p.position);
      std::cout << "episode " << ep->episode_id << ": geodesic " << field.distance(ep->start_position) << " m (file "
                << ep->length_shortest << "), follower " << path.actions.size() << " actions"
                << (path.reached ? "" : " (did not reach)") << "\n";
      if (args.has("video")) {
        fn::sim::CameraConfig cam;
        cam.width = 320;
        cam.height = 240;
        const fn::sim::Renderer renderer(rays, cam);
        fn::sim::EpisodeVideoWriter video(args.get("video"), grid);
        auto to_image = [](const fn::sim::RgbdFrame& f) {
          fn::sim::Image8 im;
          im.width = f.width;
          im.height = f.height;
          im.rgb.assign(f.rgb.begin(), f.rgb.end());
          return im;
        };
        const auto goal_frame = renderer.render({ep->goal_position, fn::sim::quaternion_to_yaw(ep->goal_rotation)});
        const auto goal_image = to_image(goal_frame);
        video.set_goal(ep->goal_position, &goal_image);
        for (const auto& p : path.poses) video.add_frame(to_image(renderer.render({p.position, p.yaw})), p);
        video.close();
        std::cout << "wrote " << args.get("video") << " (" << video.frames() << " frames)\n";
      }
    }
    fn::sim::write_png(args.get("out"), fn::sim::draw_topdown_map(grid, ov, ppm));
    std::cout << "wrote " << args.get("out") << ": " << grid.width() << " x " << grid.height() << " cells, "
              << grid.navigable_cell_count() << " navigable, " << grid.island_count() << " islands\n";
    return 0;
  });
}

}  // namespace

FEUDALNAV_COMMAND("topdown", "draw a scene's top-down navigation map (PNG), optionally an episode and video",
                  run_topdown);
