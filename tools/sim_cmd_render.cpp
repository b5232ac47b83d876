// `feudalnav render SCENE`: one RGB-D view (and optionally a top-down map) to PNG.
#include <cmath>
#include <iostream>
#include <sstream>

#include "args.hpp"
#include "command.hpp"
#include "feudalnav/sim/image_io.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/renderer.hpp"
#include "feudalnav/sim/scene_io.hpp"
#include "feudalnav/sim/scene_query.hpp"
#include "feudalnav/sim/topdown.hpp"

namespace {

Eigen::Vector3f parse_vec3(const std::string& s, const char* what) {
  std::stringstream ss(s);
  Eigen::Vector3f v;
  char c1 = 0, c2 = 0;
  if (!(ss >> v.x() >> c1 >> v.y() >> c2 >> v.z()) || c1 != ',' || c2 != ',' || !v.allFinite())
    throw fn::tools::UsageError(std::string("--") + what + " expects x,y,z (got '" + s + "')");
  return v;
}

int run_render(const std::vector<std::string>& argv) {
  return fn::tools::guarded("render", [&] {
    fn::tools::Args args("feudalnav render SCENE [options]",
                         "Renders one RGB-D view of a scene to PREFIX_rgb.png and PREFIX_depth.png\n"
                         "(and PREFIX_topdown.png with --topdown). SCENE is a scene spec: gen:test/3,\n"
                         "gen:seed/42, a .glb/.gltf/.obj file or a ROS map .yaml. Without --position the\n"
                         "agent stands at a free spot near the scene centre (or the first room's centre).");
    args.positional("SCENE", "scene spec")
        .option("position", "agent floor position x,y,z (Habitat frame, metres)")
        .option("room", "stand at a free spot near this room's centre (generated houses)")
        .option("yaw", "heading in degrees about +Y (0 looks down -Z, +90 toward -X); default: the most open view")
        .option("out", "output prefix", "view")
        .option("width", "image width", "640")
        .option("height", "image height", "480")
        .option("hfov", "horizontal field of view, degrees", "120")
        .option("sensor-height", "camera height above the agent's position, metres", "1.25")
        .option("max-depth", "depth clip, metres", "10")
        .flag("depth16", "write depth as 16-bit millimetre PNG instead of a colourised preview")
        .flag("topdown", "also write a top-down map with the agent's pose");
    if (!args.parse(argv)) return 0;
    fn::sim::CameraConfig cam;
    cam.width = args.get_int("width");
    cam.height = args.get_int("height");
    cam.hfov_deg = static_cast<float>(args.get_double("hfov"));
    cam.sensor_height = static_cast<float>(args.get_double("sensor-height"));
    cam.max_depth = static_cast<float>(args.get_double("max-depth"));
    if (cam.width <= 0 || cam.height <= 0 || cam.width > 8192 || cam.height > 8192)
      throw fn::tools::UsageError("--width/--height must be in 1..8192");
    auto scene = fn::sim::load_scene(args.get("SCENE"));
    auto rs = std::make_shared<fn::sim::RayScene>(scene);
    fn::sim::Pose pose;
    if (args.has("position")) {
      pose.position = parse_vec3(args.get("position"), "position");
    } else if (args.has("room")) {
      const int r = args.get_int("room");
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
      if (!spot) throw std::runtime_error(args.get("SCENE") + ": no free spot found for a default pose; give --position");
      pose.position = *spot;
    }
    pose.yaw = args.has("yaw") ? static_cast<float>(args.get_double("yaw") * 3.14159265358979 / 180.0)
                               : fn::sim::most_open_yaw(*rs, pose.position);
    const fn::sim::Renderer renderer(rs, cam);
    const fn::sim::RgbdFrame f = renderer.render(pose);
    const std::string prefix = args.get("out");
    fn::sim::write_png(prefix + "_rgb.png", fn::sim::frame_rgb(f));
    if (args.flag_set("depth16")) fn::sim::write_depth_png16(prefix + "_depth.png", f);
    else fn::sim::write_png(prefix + "_depth.png", fn::sim::colorize_depth(f, cam.max_depth));
    std::cout << "pose " << pose.position.x() << "," << pose.position.y() << "," << pose.position.z() << " yaw "
              << pose.yaw * 180.0 / 3.14159265358979 << " deg\nwrote " << prefix << "_rgb.png, " << prefix << "_depth.png";
    if (args.flag_set("topdown")) {
      const fn::sim::NavGrid grid = fn::sim::NavGrid::build(*rs);
      fn::sim::TopDownOverlay ov;
      ov.has_start = true;
      ov.start = pose.position;
      ov.start_yaw = pose.yaw;
      fn::sim::write_png(prefix + "_topdown.png", fn::sim::draw_topdown_map(grid, ov));
      std::cout << ", " << prefix << "_topdown.png";
    }
    std::cout << "\n";
    return 0;
  });
}

}  // namespace

FEUDALNAV_COMMAND("render", "render a scene view (RGB, depth, top-down) to PNG", run_render);
