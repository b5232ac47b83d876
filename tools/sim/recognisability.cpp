// `feudalnav sim-recognisability`: keypoint-match margin between same-room and different-room views.
#include <iostream>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/sim/house_generator.hpp"
#include "feudalnav/sim/recognisability.hpp"

namespace {

int run(const std::vector<std::string>& argv) {
  std::string scene, split = "test";
  fn::sim::RecognisabilityOptions o;  // its defaults are the options' defaults
  namespace cli = fn::tools::cli;
  auto app = cli::make_app("sim-recognisability",
                           "Renders pairs of views 0.5-1.5 m apart in the same room (headings within 30 deg)\n"
                           "and views from other rooms of the same house, and counts ORB matches that pass\n"
                           "Lowe's ratio test and fundamental-matrix RANSAC. Prints the same-room median,\n"
                           "the different-room median, their ratio (goal >= 5) and how often an anchor view\n"
                           "matches another room at least as well as its own. Default scenes: the test split.");
  app->add_option("SCENE", scene, "one scene spec (default: every house of --split)");
  app->add_option("--split", split, "split to measure when no SCENE is given");
  cli::integer(*app, "--anchors", o.anchors_per_room, "anchor views per room");
  cli::integer(*app, "--width", o.width, "image width");
  cli::integer(*app, "--height", o.height, "image height");
  cli::seed(*app, o.seed, "pose sampling seed");
  return cli::run("sim-recognisability", *app, argv, [&] {
    std::vector<std::string> specs;
    if (!scene.empty()) specs.push_back(scene);
    else specs = fn::sim::split_scene_specs(split);
    const auto rep = fn::sim::measure_recognisability(specs, o, [](int d, int n) {
      std::cerr << "\r  scenes " << d << "/" << n << std::flush;
    });
    std::cerr << "\n";
    std::cout << "anchors " << rep.anchors << ", same-room pairs " << rep.same_room.size()
              << ", different-room pairs " << rep.different_room.size() << "\n"
              << "same-room median inliers " << rep.same_median << "\n"
              << "different-room median inliers " << rep.different_median << "\n"
              << "ratio " << rep.ratio() << " (goal >= 5; different-room median floored at 1)\n"
              << "ratio-test matches before RANSAC, medians: same-room " << rep.same_matches_median
              << ", different-room " << rep.different_matches_median << "\n"
              << "anchors matching another room better than their own: " << rep.confused << " ("
              << 100.0 * rep.confusion_rate() << " %)\n"
              << "anchors matching another room at least as well (ties incl. 0 = 0): " << rep.tied_or_worse << " ("
              << 100.0 * rep.tie_rate() << " %)\n"
              << "same-room pairs with < 15 inliers: " << rep.same_below_15 << "\n";
    return 0;
  });
}

}  // namespace

FEUDALNAV_COMMAND("sim-recognisability", "measure keypoint recognisability of rooms in generated houses", run);
