// `feudalnav train waynet`: the mid-level manager, trained to predict the
// demonstrator's click from one of the paper's Table 2 inputs (rgb, rgbd,
// rgbd3, rgbd_mpm, rgbd_mpm3). For the map variants the memory proxy map of
// each frame is the one the high-level manager builds along the trajectory
// (the encoder and alpha given). With --val it scores held-out frames: click
// error in pixels and the share in the demonstrator's worker-grid cell, and
// draws predicted against demonstrated clicks (the paper's qualitative figure).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/cli.hpp"
#include "learning/train.hpp"
#include "feudalnav/learning/waynet_frames.hpp"
#include "feudalnav/learning/dataset.hpp"
#include "feudalnav/learning/evaluation.hpp"

namespace fn::tools {
namespace {

/// A DAgger round's record (ROOT/dagger.json, written by collect --dagger) with its root, or null.
nlohmann::json dagger_record(const std::string& root) {
  const std::string file = root + "/dagger.json";
  std::ifstream in(file);
  if (!in) return nullptr;
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    if (!j.is_object()) throw std::runtime_error("not a JSON object");
    j["data"] = root;
    return j;
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": " + e.what());
  }
}

int run_train_waynet(const std::vector<std::string>& argv) {
  TrainRun run;
  run.argv = {"train", "waynet"};
  run.argv.insert(run.argv.end(), argv.begin(), argv.end());
  nets::NetSpec spec;
  spec.kind = "waynet", spec.variant = "rgbd_mpm", spec.width = 16, spec.input_width = 96, spec.input_height = 72;
  spec.bins_x = 16, spec.bins_y = 12;
  std::string head = "heatmap";
  std::vector<std::string> data = {"data/demos"};
  std::string val = "data/demos-val", encoder = "models/hlm-encoder.pt", figure_dir = "docs/learning";
  double alpha = -1;
  int figure_frames = 8;
  run.options.steps = 3000, run.options.batch = 32, run.options.learning_rate = 1e-3;
  auto app = cli::make_app("train waynet", "Trains WayNet on the demonstrations' clicks for one input variant.");
  app->add_option("--variant", spec.variant, "rgb, rgbd, rgbd3, rgbd_mpm or rgbd_mpm3")
      ->capture_default_str()->check(CLI::IsMember(nets::variant_names()));
  app->add_option("--data", data, "dataset root (LAVN layout); repeat it to train on the union (DAgger's rounds)")
      ->capture_default_str();
  app->add_option("--val", val, "held-out dataset root to score on ('' = none)")->capture_default_str();
  app->add_option("--encoder", encoder, "the high-level manager's encoder (map variants)")->capture_default_str();
  cli::number(*app, "--alpha", alpha, "memory proxy map alpha (default: the encoder's calibrated alpha, ENCODER.json)");
  app->add_option("--head", head, "heatmap (a mode over bins) or regress (the paper's regression, MSE)")
      ->capture_default_str()->check(CLI::IsMember({"heatmap", "regress"}));
  cli::integer(*app, "--bins-x", spec.bins_x, "heatmap bins across the image")->capture_default_str();
  cli::integer(*app, "--bins-y", spec.bins_y, "heatmap bins down the image")->capture_default_str();
  cli::integer(*app, "--width", spec.width, "ResNet-18 first-stage channels")->capture_default_str();
  cli::integer(*app, "--input-width", spec.input_width, "input width, pixels")->capture_default_str();
  cli::integer(*app, "--input-height", spec.input_height, "input height, pixels")->capture_default_str();
  app->add_option("--figure-dir", figure_dir, "where the held-out figure goes (waynet-VARIANT.png)")->capture_default_str();
  add_train_options(*app, run, "");
  app->get_option("--out")->default_str("models/waynet-VARIANT.pt, the bundled graphs' weights");
  return cli::run("train waynet", *app, argv, [&] {
    if (head == "regress") spec.bins_x = spec.bins_y = 0;
    spec.check();
    nets::set_torch_threads(std::max(1, run.threads));  // before the maps' encoder passes, too
    if (run.out.empty()) {  // models/waynet-rgbd-mpm.pt for rgbd_mpm: the graphs' names
      std::string name = spec.variant;
      std::replace(name.begin(), name.end(), '_', '-');
      run.out = "models/waynet-" + name + ".pt";
    }
    const bool maps = nets::variant_has_map(spec.variant);
    std::shared_ptr<nets::Net> enc;
    if (maps) {
      enc = nets::Net::load(encoder);
      if (alpha < 0) alpha = learning::calibrated_alpha(encoder);
      if (alpha < 0) throw UsageError("no --alpha and " + encoder + ".json has none: run eval-encoders or give --alpha");
    }
    std::vector<std::string> dirs;
    std::string data_text;
    nlohmann::json dagger_rounds = nlohmann::json::array();
    for (const auto& root : data) {
      const auto found = dataset_dirs(root);
      dirs.insert(dirs.end(), found.begin(), found.end());
      data_text += (data_text.empty() ? "" : " + ") + root;
      if (const auto round = dagger_record(root); !round.is_null()) dagger_rounds.push_back(round);
    }
    learning::FrameSet set = learning::load_waynet_frames(dirs, spec.input_width, spec.input_height, spec.variant, enc.get(), alpha);
    std::ofstream log;
    auto bar = start_training(run, "waynet " + spec.variant, log);
    nets::Net net(spec, run.options.seed);
    const auto fill = [&](const std::vector<int>& rows, float* out) { learning::fill_variant(set, spec.variant, rows, out); };
    const double loss = nets::train_waynet(net, int(set.size()), fill, set.click, run.options);
    net.save(run.out);
    bar->finish();
    const double seconds = bar->elapsed_seconds();
    nlohmann::json record = {{"kind", "waynet"},
                             {"variant", spec.variant},
                             {"data", data_text},
                             {"trajectories", dirs.size()},
                             {"frames", set.size()},
                             {"final_loss", loss},
                             {"samples_per_second", run.samples_per_second(seconds, run.options.batch)},
                             {"spec", {{"width", spec.width}, {"input", {spec.input_width, spec.input_height}}, {"head", head},
                                       {"bins", {spec.bins_x, spec.bins_y}}}}};
    if (maps) record["encoder"] = encoder, record["alpha"] = alpha;
    if (!dagger_rounds.empty()) record["dagger"] = dagger_rounds;
    std::printf("train waynet: %s -> %s, final loss %.5f, %.0f s\n", spec.variant.c_str(), run.out.c_str(), loss, seconds);
    if (!val.empty()) {
      const auto vdirs = dataset_dirs(val);
      learning::FrameSet vset = learning::load_waynet_frames(vdirs, spec.input_width, spec.input_height, spec.variant, enc.get(), alpha);
      std::vector<int> rows(vset.size());
      for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = int(i);
      const auto predicted = learning::predict_clicks(net, vset, rows);
      const auto score = learning::score_clicks(vset, rows, predicted);
      // The always-centre guess and the training clicks' mean, to read the score against.
      std::vector<float> centre(rows.size() * 2);
      double mx = 0, my = 0;
      for (std::size_t i = 0; i < set.size(); ++i) mx += set.click[2 * i], my += set.click[2 * i + 1];
      for (std::size_t i = 0; i < rows.size(); ++i) centre[2 * i] = float(mx / set.size()), centre[2 * i + 1] = float(my / set.size());
      const auto mean_guess = learning::score_clicks(vset, rows, centre);
      std::printf("held out (%d frames of %zu trajectories): click error mean %.1f px, median %.1f px; in the demonstrator's cell %.1f %%"
                  " (mean-click guess: %.1f px, %.1f %%)\n",
                  score.samples, vdirs.size(), score.mean_px, score.median_px, 100 * score.same_cell, mean_guess.mean_px,
                  100 * mean_guess.same_cell);
      record["val"] = {{"data", val},
                       {"frames", score.samples},
                       {"click_error_mean_px", score.mean_px},
                       {"click_error_median_px", score.median_px},
                       {"same_cell", score.same_cell},
                       {"mean_click_guess", {{"click_error_mean_px", mean_guess.mean_px}, {"same_cell", mean_guess.same_cell}}}};
      std::vector<int> shown, shown_rows;
      std::vector<float> shown_pred;
      for (int k = 0; k < figure_frames; ++k) {
        const int r = int((std::size_t(k) * 2 + 1) * rows.size() / std::size_t(2 * figure_frames));
        shown.push_back(r);
        shown_pred.push_back(predicted[2 * std::size_t(r)]), shown_pred.push_back(predicted[2 * std::size_t(r) + 1]);
      }
      std::filesystem::create_directories(figure_dir);
      const std::string fig = figure_dir + "/waynet-" + spec.variant + ".png";
      char title[160];
      std::snprintf(title, sizeof title, "WayNet %s on held-out frames: demonstrated (green) vs predicted (red); mean error %.0f px",
                    spec.variant.c_str(), score.mean_px);
      learning::write_clicks_png(fig, vset, shown, shown_pred, 4, title);
      std::printf("wrote %s\n", fig.c_str());
    }
    write_record(run, seconds, record);
    return 0;
  });
}

TrainSubcommand waynet_command("waynet", "the mid-level manager for one input variant", run_train_waynet);

}  // namespace
}  // namespace fn::tools
