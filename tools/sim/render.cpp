// `feudalnav render SCENE`: one RGB-D view (and optionally a top-down map) to
// PNG, or many views of one scene (--poses FILE) with the scene loaded once.
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/sim/floors.hpp"
#include "feudalnav/sim/image_io.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/scene_io.hpp"
#include "feudalnav/sim/scene_query.hpp"
#include "feudalnav/sim/topdown.hpp"

namespace {

/// Where to stand when the scene centre and room centres have no free spot
/// nearby (an obstacle over the centre, a plan whose rooms are far from it):
/// the navigable cell of the largest island nearest to that island's centroid.
std::optional<Eigen::Vector3f> navigable_spot(const fn::sim::NavGrid& grid) {
  int largest = -1;
  for (int k = 0; k < grid.island_count(); ++k)
    if (largest < 0 || grid.island_cell_count(k) > grid.island_cell_count(largest)) largest = k;
  if (largest < 0) return std::nullopt;
  Eigen::Vector3d mean(0, 0, 0);
  for (int j = 0; j < grid.height(); ++j)
    for (int i = 0; i < grid.width(); ++i)
      if (grid.island_of_cell(i, j) == largest) mean += grid.cell_center(i, j).cast<double>();
  mean /= double(grid.island_cell_count(largest));
  std::optional<Eigen::Vector3f> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (int j = 0; j < grid.height(); ++j)
    for (int i = 0; i < grid.width(); ++i) {
      if (grid.island_of_cell(i, j) != largest) continue;
      const Eigen::Vector3f c = grid.cell_center(i, j);
      const double d = std::hypot(c.x() - mean.x(), c.z() - mean.z());
      if (d < best_d) best_d = d, best = c;
    }
  return best;
}

Eigen::Vector3f parse_vec3(const std::string& s, const char* what) {
  std::stringstream ss(s);
  Eigen::Vector3f v;
  char c1 = 0, c2 = 0;
  std::string rest;
  if (!(ss >> v.x() >> c1 >> v.y() >> c2 >> v.z()) || c1 != ',' || c2 != ',' || !v.allFinite() || (ss >> rest))
    throw fn::tools::UsageError(std::string("--") + what + " expects x,y,z (got '" + s + "')");
  return v;
}

/// One view of a --poses file.
struct NamedPose {
  fn::sim::Pose pose;
  std::string name;
};

/// A --poses file: one view a line, "x,y,z yaw_degrees [name]" (# starts a comment); views without
/// a name are numbered by their line order (000, 001, ...). Errors name the file and line.
std::vector<NamedPose> read_poses(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open poses file " + path);
  std::vector<NamedPose> out;
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::stringstream words(line);
    std::string xyz, name, extra;
    double yaw = 0;
    if (!(words >> xyz)) continue;  // blank or comment
    const auto fail = [&](const std::string& why) {
      throw fn::tools::UsageError(path + ":" + std::to_string(line_number) + ": " + why +
                                  " (a line is 'x,y,z yaw_degrees [name]')");
    };
    if (!(words >> yaw) || !std::isfinite(yaw)) fail("no yaw in degrees after the position");
    words >> name;
    if (words >> extra) fail("'" + extra + "' after the name");
    for (const char c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.')
        fail("the name '" + name + "' is not letters, digits, '_', '-' and '.' (it names files)");
    NamedPose p;
    try {
      p.pose.position = parse_vec3(xyz, "poses");
    } catch (const fn::tools::UsageError&) {
      fail("'" + xyz + "' is not x,y,z");
    }
    p.pose.yaw = static_cast<float>(yaw * 3.14159265358979 / 180.0);
    char number[16];
    std::snprintf(number, sizeof number, "%03zu", out.size());
    p.name = name.empty() ? number : name;
    out.push_back(p);
  }
  if (out.empty()) throw fn::tools::UsageError(path + ": no poses (one 'x,y,z yaw_degrees [name]' a line)");
  return out;
}

int run_render(const std::vector<std::string>& argv) {
  std::string scene_spec, position, prefix = "view", poses_file;
  int room = -1;
  double yaw = std::numeric_limits<double>::quiet_NaN(), floor_level = 0;
  bool depth16 = false, topdown = false;
  fn::sim::CameraConfig cam;
  double hfov = 120, sensor_height = 1.25, max_depth = 10;
  namespace cli = fn::tools::cli;
  auto app = cli::make_app("render",
                           "Renders one RGB-D view of a scene to PREFIX_rgb.png and PREFIX_depth.png\n"
                           "(and PREFIX_topdown.png with --topdown). SCENE is a scene spec: gen:test/3,\n"
                           "gen:seed/42, a .glb/.gltf/.obj file or a ROS map .yaml. Without --position the\n"
                           "agent stands at a free spot near the scene centre (or the first room's centre), else on\n"
                           "the navigable cell nearest the middle of the largest island. --floor-level picks\n"
                           "the storey of a multi-storey scene (the level nearest that height, as gen-episodes\n"
                           "and the simulator do; `topdown --levels` lists them).");
  app->add_option("SCENE", scene_spec, "scene spec")->required();
  app->add_option("--position", position, "agent floor position x,y,z (Habitat frame, metres)");
  app->add_option("--poses", poses_file,
                  "render many views with the scene loaded once: a file of 'x,y,z yaw_degrees [name]' lines, "
                  "each to PREFIX_NAME_rgb.png and PREFIX_NAME_depth.png (NAME: 000, 001, ... when not given)");
  auto* room_opt = cli::integer(*app, "--room", room, "stand at a free spot near this room's centre (generated houses)");
  room_opt->default_str("");
  auto* floor_opt = cli::number(*app, "--floor-level", floor_level,
                                "stand on the storey nearest this height, metres (middle of its largest island)");
  floor_opt->default_str("");
  auto* yaw_opt = cli::number(*app, "--yaw", yaw, "heading in degrees about +Y (0 looks down -Z, +90 toward -X)");
  yaw_opt->default_str("the most open view");
  cli::out(*app, prefix, "output prefix");
  cli::integer(*app, "--width", cam.width, "image width");
  cli::integer(*app, "--height", cam.height, "image height");
  cli::number(*app, "--hfov", hfov, "horizontal field of view, degrees")->check(cli::number_in(0, 180, true, true));
  cli::number(*app, "--sensor-height", sensor_height, "camera height above the agent's position, metres");
  cli::number(*app, "--max-depth", max_depth, "depth clip, metres");
  app->add_flag("--depth16", depth16, "write depth as 16-bit millimetre PNG instead of a colourised preview");
  app->add_flag("--topdown", topdown, "also write a top-down map with the agent's pose");
  return cli::run("render", *app, argv, [&] {
    cam.hfov_deg = static_cast<float>(hfov);
    cam.sensor_height = static_cast<float>(sensor_height);
    cam.max_depth = static_cast<float>(max_depth);
    if (cam.width <= 0 || cam.height <= 0 || cam.width > 8192 || cam.height > 8192)
      throw fn::tools::UsageError("--width/--height must be in 1..8192");
    std::vector<NamedPose> poses;
    if (!poses_file.empty()) {
      for (const char* single : {"--position", "--room", "--floor-level", "--yaw"})
        if (app->get_option(single)->count() > 0)
          throw fn::tools::UsageError(std::string("--poses gives every view's position and yaw: not with ") + single);
      poses = read_poses(poses_file);
    }
    auto scene = fn::sim::load_scene(scene_spec);
    auto rs = std::make_shared<fn::sim::RayScene>(scene);
    const fn::sim::FloorGrids grids(rs);
    const fn::sim::Renderer renderer(rs, cam);
    // One view to PREFIX_rgb.png, PREFIX_depth.png (and PREFIX_topdown.png).
    const auto write_view = [&](const fn::sim::Pose& pose, const std::string& out) {
      const fn::sim::RgbdFrame f = renderer.render(pose);
      fn::sim::write_png(out + "_rgb.png", fn::sim::frame_rgb(f));
      if (depth16) fn::sim::write_depth_png16(out + "_depth.png", f);
      else fn::sim::write_png(out + "_depth.png", fn::sim::colorize_depth(f, cam.max_depth));
      std::cout << "pose " << pose.position.x() << "," << pose.position.y() << "," << pose.position.z() << " yaw "
                << pose.yaw * 180.0 / 3.14159265358979 << " deg\nwrote " << out << "_rgb.png, " << out << "_depth.png";
      if (topdown) {
        const fn::sim::NavGrid& grid = grids.at(pose.position.y());
        fn::sim::TopDownOverlay ov;
        ov.has_start = true;
        ov.start = pose.position;
        ov.start_yaw = pose.yaw;
        fn::sim::write_png(out + "_topdown.png", fn::sim::draw_topdown_map(grid, ov));
        std::cout << ", " << out << "_topdown.png";
      }
      std::cout << "\n";
    };
    if (!poses.empty()) {
      for (const NamedPose& p : poses) write_view(p.pose, prefix + "_" + p.name);
      return 0;
    }
    fn::sim::Pose pose;
    if (!position.empty() && floor_opt->count() > 0) throw fn::tools::UsageError("give --position or --floor-level, not both");
    if (floor_opt->count() > 0) {
      auto spot = navigable_spot(grids.at(static_cast<float>(floor_level)));
      if (!spot) throw std::runtime_error(scene_spec + ": the storey nearest " + std::to_string(floor_level) +
                                          " m has no navigable cell to stand on");
      pose.position = *spot;
    } else if (!position.empty()) {
      pose.position = parse_vec3(position, "position");
    } else if (room_opt->count() > 0) {
      const int r = room;
      if (r < 0 || r >= static_cast<int>(scene->rooms.size()))
        throw fn::tools::UsageError("--room " + std::to_string(r) + ": the scene has " +
                                    std::to_string(scene->rooms.size()) + " rooms");
      const auto& room = scene->rooms[r];
      const Eigen::Vector2f c = 0.5f * (room.min_xz + room.max_xz);
      auto spot = fn::sim::free_spot_near(*rs, {c.x(), 0.0f, c.y()});
      if (!spot) throw std::runtime_error("room " + std::to_string(r) + " has no free spot near its centre");
      pose.position = *spot;
    } else {
      auto spot = fn::sim::default_spot(*rs);
      if (!spot) spot = navigable_spot(grids.lowest());
      if (!spot) throw std::runtime_error(scene_spec + ": the scene has no navigable cell to stand on; give --position");
      pose.position = *spot;
    }
    pose.yaw = yaw_opt->count() > 0 ? static_cast<float>(yaw * 3.14159265358979 / 180.0)
                               : fn::sim::most_open_yaw(*rs, pose.position);
    write_view(pose, prefix);
    return 0;
  });
}

}  // namespace

FEUDALNAV_COMMAND("render", "render a scene view (RGB, depth, top-down) to PNG", run_render);
