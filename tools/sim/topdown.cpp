// `feudalnav topdown`: a scene's top-down navigation map as PNG, optionally with
// an episode's start, goal and shortest path (and an MP4 of the follower).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/floors.hpp"
#include "feudalnav/sim/follower.hpp"
#include "feudalnav/sim/geodesic.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/scene_checks.hpp"
#include "feudalnav/sim/scene_io.hpp"
#include "feudalnav/sim/topdown.hpp"
#include "feudalnav/sim/video.hpp"

namespace {

int run_topdown(const std::vector<std::string>& argv) {
  std::string scene_arg, out = "topdown.png", episodes, episode_id = "0", video, walkable = "rays";
  double ppm_arg = 40, cell = 0.05, radius = 0.1, floor_level = 0, floor_band = 0;
  bool list_levels = false, check = false;
  namespace cli = fn::tools::cli;
  auto app = cli::make_app("topdown",
                           "Draws the navigation grid of SCENE (gen:test/3, a .glb/.obj file or a map .yaml) like\n"
                           "Habitat's top-down map: navigable (light blue), too close to obstacles (grey), obstacles\n"
                           "(dark), outside (white). With --episodes FILE --episode ID it adds that episode's start\n"
                           "(green, with heading), goal (red) and the shortest-path follower's trajectory (blue);\n"
                           "--video also writes an MP4 of the follower: the rendered view beside the map.\n"
                           "A multi-storey scene has a grid per storey: the episode's, the one nearest\n"
                           "--floor-level, or the lowest; --levels lists the levels found.");
  app->add_option("SCENE", scene_arg, "scene spec or file (default with --episodes: the episode's scene)");
  auto* out_opt = cli::out(*app, out, "PNG to write");
  cli::number(*app, "--ppm", ppm_arg, "pixels per metre")->check(cli::number_in(0, 1000, true));
  cli::number(*app, "--cell", cell, "grid cell size, metres")->check(cli::number_in(0, 1, true));
  cli::number(*app, "--radius", radius, "agent radius, metres");
  auto* floor_opt = cli::number(*app, "--floor-level", floor_level, "draw the storey nearest this height, metres");
  floor_opt->default_str("the lowest, or the episode's");
  cli::number(*app, "--floor-band", floor_band,
              "stand only on surfaces within this height of the storey's floor, metres (0.2: the walking surface only, "
              "as gen-episodes --floor-band)")
      ->check(cli::number_in(0, 10, true));
  app->add_flag("--levels", list_levels,
                "print the levels where an agent can stand (height, area, indoor share, the drawn grid's cells there); "
                "the map is drawn only when --out is given too");
  app->add_option("--walkable", walkable,
                  "where walkable surfaces and obstacles come from: rays (the default; reads face winding) or recast "
                  "(Recast's heightfield of every triangle, as Habitat's navmesh; for meshes of any winding)")
      ->check(CLI::IsMember({"rays", "recast"}));
  app->add_flag("--check", check,
                "check the scene before using it: up axis, unit, islands, and (with rays) the navigable area against "
                "Recast's; prints warnings, exits 0; the map is drawn only when --out is given too");
  app->add_option("--episodes", episodes, "an episode file (*.json.gz) to draw one episode of");
  app->add_option("--episode", episode_id, "episode id in --episodes");
  app->add_option("--video", video, "also write an MP4 of the follower walking the episode");
  return cli::run("topdown", *app, argv, [&] {
    if (!video.empty() && episodes.empty()) throw fn::tools::UsageError("--video needs --episodes");
    if (scene_arg.empty() && episodes.empty()) throw fn::tools::UsageError("missing argument SCENE (see --help)");
    std::vector<fn::sim::Episode> eps;
    const fn::sim::Episode* ep = nullptr;
    if (!episodes.empty()) {
      eps = fn::sim::read_episodes(episodes);
      for (const auto& e : eps)
        if (e.episode_id == episode_id) ep = &e;
      if (!ep) throw std::runtime_error(episodes + ": no episode with id " + episode_id);
      if (!scene_arg.empty() && !fn::sim::same_scene(fn::sim::scene_id_for(scene_arg), ep->scene_id))
        throw fn::tools::UsageError("episode " + ep->episode_id + " is in scene " + ep->scene_id + ", not " +
                                    scene_arg + " (omit SCENE to use the episode's)");
    }
    const std::string spec = !scene_arg.empty() ? scene_arg : fn::sim::scene_spec_for(ep->scene_id);
    auto scene = [&] {
      try {
        return fn::sim::load_scene(spec);
      } catch (const std::runtime_error& e) {
        if (scene_arg.empty())  // the scene came from the episode: say which file sent us there
          throw std::runtime_error(episodes + ": episode " + ep->episode_id + "'s scene_id '" + ep->scene_id +
                                   "' does not load: " + e.what());
        throw;
      }
    }();
    auto rays = std::make_shared<const fn::sim::RayScene>(scene);
    fn::sim::NavGridConfig cfg;
    cfg.cell_size = static_cast<float>(cell);
    cfg.agent_radius = static_cast<float>(radius);
    if (floor_band > 0) cfg.floor_band = static_cast<float>(floor_band), cfg.band_every_storey = true;
    cfg.surface = fn::sim::parse_walkable_surface(walkable);
    const fn::sim::FloorGrids grids(rays, cfg);
    const auto& levels = grids.levels();
    if (ep && floor_opt->count() > 0) throw fn::tools::UsageError("--floor-level and --episodes: the episode decides the storey");
    const fn::sim::NavGrid& grid = ep                      ? grids.at(ep->start_position.y())
                                   : floor_opt->count() > 0 ? grids.at(static_cast<float>(floor_level))
                                                            : grids.lowest();
    if (list_levels) {
      // Navigable cells of the drawn grid within NRNS's 0.35 m of each level: the floor's own
      // area, without furniture tops (a bed is 0.5 m above its floor).
      std::cout << "level  height m  area m2  indoor share  navigable cells here\n";
      for (std::size_t k = 0; k < levels.size(); ++k) {
        std::size_t here = 0;
        for (int j = 0; j < grid.height(); ++j)
          for (int i = 0; i < grid.width(); ++i)
            here += grid.navigable_cell(i, j) && std::abs(grid.floor_y(i, j) - levels[k].y) <= 0.35f;
        std::printf("%5zu  %8.2f  %7.1f  %10.0f %%  %20zu%s\n", k, levels[k].y, levels[k].area_m2,
                    100.0 * levels[k].covered_share, here, levels[k].indoor() ? "  (a floor)" : "");
      }
      if (out_opt->count() == 0 && !ep && !check) return 0;  // a question about the scene: no file left behind
    }
    if (check) {
      const fn::sim::SceneCheck result = fn::sim::check_scene(*rays, grid);
      const auto& f = result.figures;
      std::printf("check %s (walkable surface: %s%s):\n", spec.c_str(), walkable.c_str(),
                  grid.config().floor_level ? ", one storey" : "");
      std::printf("  extent       %.2f x %.2f x %.2f m (x, y up, z)\n", f.extent_x, f.extent_y, f.extent_z);
      std::printf("  navigable    %.1f m2 in %d islands of at least 1 m2 (the largest %.0f %%)\n", f.navigable_m2,
                  f.large_islands, 100.0 * f.largest_island_share);
      if (walkable == "rays") std::printf("  by Recast    %.1f m2 navigable\n", f.recast_navigable_m2);
      for (const auto& w : result.warnings) std::cerr << "topdown: warning: " << spec << ": " << w << "\n";
      if (result.warnings.empty()) std::cout << "  no warnings\n";
      if (out_opt->count() == 0 && !ep) return 0;
    }
    fn::sim::TopDownOverlay ov;
    const float ppm = static_cast<float>(ppm_arg);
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
      if (!video.empty()) {
        fn::sim::CameraConfig cam;
        cam.width = 320;
        cam.height = 240;
        const fn::sim::Renderer renderer(rays, cam);
        fn::sim::EpisodeVideoWriter writer(video, grid);
        auto to_image = [](const fn::sim::RgbdFrame& f) {
          fn::sim::Image8 im;
          im.width = f.width;
          im.height = f.height;
          im.rgb.assign(f.rgb.begin(), f.rgb.end());
          return im;
        };
        const auto goal_frame = renderer.render({ep->goal_position, fn::sim::quaternion_to_yaw(ep->goal_rotation)});
        const auto goal_image = to_image(goal_frame);
        writer.set_goal(ep->goal_position, &goal_image);
        for (const auto& p : path.poses) writer.add_frame(to_image(renderer.render({p.position, p.yaw})), p);
        writer.close();
        std::cout << "wrote " << video << " (" << writer.frames() << " frames)\n";
      }
    }
    fn::sim::write_png(out, fn::sim::draw_topdown_map(grid, ov, ppm));
    std::cout << "wrote " << out << ": " << grid.width() << " x " << grid.height() << " cells, "
              << grid.navigable_cell_count() << " navigable, " << grid.island_count()
              << (grid.island_count() == 1 ? " island" : " islands");
    if (grid.config().floor_level) std::printf(" (the storey at %.2f m)", *grid.config().floor_level);
    std::cout << "\n";
    return 0;
  });
}

}  // namespace

FEUDALNAV_COMMAND("topdown", "draw a scene's top-down navigation map (PNG), optionally an episode and video",
                  run_topdown);
