// `feudalnav gen-scenes`: writes a split's generated houses as GLB (and OBJ).
#include <chrono>
#include <filesystem>
#include <iostream>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/sim/house_generator.hpp"
#include "feudalnav/sim/scene_io.hpp"

namespace {

int run_gen_scenes(const std::vector<std::string>& argv) {
  std::string split = "test", out = "scenes";
  int first = 0, count = -1;
  bool obj = false, list = false, gibson = false;
  namespace cli = fn::tools::cli;
  auto app = cli::make_app("gen-scenes",
                           "Generates the procedural houses of a split and writes each as OUT/<split>_<i>.glb\n"
                           "(binary glTF 2.0, Y up, metres, textures embedded), loadable as a scene file\n"
                           "and in Blender/MeshLab. The same split and index always give the same house.\n"
                           "--gibson writes them as Habitat sees a Gibson scan instead: gravity along -Z, no\n"
                           "surface kinds, rooms or marks, so that a pipeline meant for Gibson .glb files can be\n"
                           "tried end to end on houses we can ship.");
  app->add_option("--split", split, "train, val or test");
  cli::out(*app, out, "output directory");
  cli::integer(*app, "--first", first, "first house index");
  cli::integer(*app, "--count", count, "number of houses")->default_str("the whole split from --first");
  app->add_flag("--obj", obj, "also write OBJ + MTL + PNG textures");
  app->add_flag("--gibson", gibson, "write Gibson-style scans (Z up, geometry only)");
  app->add_flag("--list", list, "only print the split's scene specs");
  return cli::run("gen-scenes", *app, argv, [&] {
    int n = 0;
    try {
      n = fn::sim::split_size(split);
    } catch (const std::exception& e) {
      throw fn::tools::UsageError(e.what());
    }
    if (list) {
      for (const auto& s : fn::sim::split_scene_specs(split)) std::cout << s << "\n";
      return 0;
    }
    if (app->count("--count") && count < 1) throw fn::tools::UsageError("--count must be at least 1, got " + std::to_string(count));
    if (count < 0) count = n - first;
    if (first < 0 || count < 0 || first + count > n)
      throw fn::tools::UsageError("--first/--count outside the split (it has " + std::to_string(n) + " houses)");
    const std::filesystem::path dir = out;
    std::filesystem::create_directories(dir);
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = first; i < first + count; ++i) {
      const std::string spec = "gen:" + split + "/" + std::to_string(i);
      auto scene = fn::sim::load_scene(spec);
      const std::string base = (dir / (split + "_" + std::to_string(i))).string();
      fn::sim::export_glb(*scene, base + ".glb", gibson ? fn::sim::GlbStyle::Gibson : fn::sim::GlbStyle::FeudalNav);
      if (obj) fn::sim::export_obj(*scene, base + ".obj");
      float area = 0;
      for (const auto& r : scene->rooms) area += (r.max_xz - r.min_xz).prod();
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cout << "[" << (i - first + 1) << "/" << count << "] " << spec << " -> " << base << ".glb  rooms "
                << scene->rooms.size() << ", " << static_cast<int>(area) << " m2, " << scene->triangle_count()
                << " triangles  (" << static_cast<int>(secs) << " s)" << std::endl;
    }
    return 0;
  });
}

}  // namespace

FEUDALNAV_COMMAND("gen-scenes", "write a split's procedural houses as GLB/OBJ", run_gen_scenes);
