// `feudalnav eval-waynet`: scores trained WayNets on held-out demonstrations,
// on the inputs each was trained on (its variant's frames and maps): click
// error, the share in the demonstrator's worker-grid cell, and the confusion
// of cells (which cell the network picks for each cell the demonstrator
// clicked). The confusion answers what the click error cannot: whether a
// network that turns on the spot turns the demonstrator's way.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "learning/train.hpp"
#include "feudalnav/learning/waynet_frames.hpp"
#include "feudalnav/learning/evaluation.hpp"

namespace fn::tools {
namespace {

int run_eval_waynet(const std::vector<std::string>& argv) {
  std::string val = "data/demos-val", encoder = "models/hlm-encoder.pt", out;
  std::vector<std::string> models;
  double alpha = -1;
  int threads = 1;
  auto app = cli::make_app("eval-waynet",
                           "Scores WayNet model files on held-out demonstrations: click error, the share in the\n"
                           "demonstrator's worker-grid cell, and the confusion of cells (rows: the demonstrator's cell,\n"
                           "columns: the predicted one, % of the row). Map variants get the memory proxy maps the\n"
                           "high-level manager builds along each trajectory (--encoder, --alpha), as in training.");
  app->add_option("models", models, "WayNet model files")->required();
  app->add_option("--val", val, "held-out dataset root (LAVN layout)")->capture_default_str();
  app->add_option("--encoder", encoder, "the high-level manager's encoder (map variants)")->capture_default_str();
  cli::number(*app, "--alpha", alpha, "memory proxy map alpha (default: the encoder's calibrated alpha, ENCODER.json)");
  cli::threads(*app, threads);
  app->add_option("--out", out, "also write the scores and confusions to this JSON file");
  return cli::run("eval-waynet", *app, argv, [&] {
    nets::set_torch_threads(cli::thread_count(threads));
    std::vector<std::shared_ptr<nets::Net>> nets;
    for (const auto& m : models) {
      nets.push_back(nets::Net::load(m));
      if (nets.back()->spec().kind != "waynet")
        throw std::runtime_error(m + ": a model of kind '" + nets.back()->spec().kind + "', not a WayNet");
    }
    std::shared_ptr<nets::Net> enc;
    for (const auto& n : nets)
      if (nets::variant_has_map(n->spec().variant) && !enc) {
        enc = nets::Net::load(encoder);
        if (alpha < 0) alpha = learning::calibrated_alpha(encoder);
        if (alpha < 0) throw UsageError("no --alpha and " + encoder + ".json has none: run eval-encoders or give --alpha");
      }
    const auto dirs = dataset_dirs(val);
    // One frame set per input (size, with or without maps): models of the same input share it.
    std::map<std::tuple<int, int, bool>, learning::FrameSet> sets;
    nlohmann::json report = nlohmann::json::array();
    for (std::size_t k = 0; k < nets.size(); ++k) {
      const nets::NetSpec& s = nets[k]->spec();
      const auto key = std::make_tuple(s.input_width, s.input_height, nets::variant_has_map(s.variant));
      if (!sets.count(key)) sets[key] = learning::load_waynet_frames(dirs, s.input_width, s.input_height, s.variant, enc.get(), alpha);
      const learning::FrameSet& set = sets[key];
      std::vector<int> rows(set.size());
      for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = int(i);
      const auto score = learning::score_clicks(set, rows, learning::predict_clicks(*nets[k], set, rows));
      // Of the demonstrator's turns on the spot: the same turn, the opposite one, a cell that walks.
      const auto& c = score.cells;
      constexpr std::size_t kLeft = 4, kRight = 5;  // cell_index of the turns on the spot
      int turns = 0;
      for (std::size_t p = 0; p < c[kLeft].size(); ++p) turns += c[kLeft][p] + c[kRight][p];
      const int same = c[kLeft][kLeft] + c[kRight][kRight], opposite = c[kLeft][kRight] + c[kRight][kLeft];
      std::printf("\n## %s (%s)\n%d held-out frames of %zu trajectories: click error mean %.1f px, median %.1f px; "
                  "in the demonstrator's cell %.1f %%\n",
                  models[k].c_str(), s.variant.c_str(), score.samples, dirs.size(), score.mean_px, score.median_px,
                  100 * score.same_cell);
      if (turns > 0)
        std::printf("of the demonstrator's %d turns on the spot: the same turn %.1f %%, the opposite turn %.1f %%\n", turns,
                    100.0 * same / turns, 100.0 * opposite / turns);
      std::printf("\n%s", learning::cell_confusion_markdown(score).c_str());
      nlohmann::json cells = nlohmann::json::array();
      for (const auto& row : c) cells.push_back(row);
      report.push_back({{"model", models[k]},
                        {"variant", s.variant},
                        {"frames", score.samples},
                        {"click_error_mean_px", score.mean_px},
                        {"click_error_median_px", score.median_px},
                        {"same_cell", score.same_cell},
                        {"cells", cells}});
    }
    if (!out.empty()) {
      std::ofstream f(out);
      f << report.dump(2) << "\n";
      if (!f) throw std::runtime_error(out + ": cannot write");
    }
    return 0;
  });
}

}  // namespace
FEUDALNAV_COMMAND("eval-waynet", "score WayNets on held-out demonstrations: click error, cell, cell confusion",
                  run_eval_waynet);
}  // namespace fn::tools
