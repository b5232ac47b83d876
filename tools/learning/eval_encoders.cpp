// `feudalnav eval-encoders`: how well each encoder's feature distances follow
// ground-truth geodesic distance on held-out trajectories (Spearman's rho per
// trajectory, then the mean), the paper's figure (the ground-truth distance
// matrix of one trajectory beside each encoder's), and the calibration of the
// memory proxy map's alpha for the first encoder: the alpha whose clusters
// per trajectory match the keypoint clusters' (psi) on the same frames.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/learning/clusters.hpp"
#include "feudalnav/learning/evaluation.hpp"
#include "feudalnav/framework/progress.hpp"

namespace fn::tools {
namespace {

int run_eval_encoders(const std::vector<std::string>& argv) {
  std::string val = "data/demos-val", out = "docs/learning";
  std::vector<std::string> models;
  int frames_per = 60, figure_trajectory = 0;
  std::uint64_t untrained_seed = 1;
  double psi = 0.71;
  bool untrained = true;
  auto app = cli::make_app("eval-encoders",
                           "Scores encoders on held-out trajectories: Spearman's rho of feature MSE against ground-truth\n"
                           "geodesic distance, over every pair of (up to --frames) frames per trajectory, averaged over\n"
                           "trajectories. Writes OUT/encoders.json, OUT/encoder_distances.png (the paper's figure) and\n"
                           "calibrates alpha for the first model against the keypoint clusters (run `cluster VAL` first).");
  app->add_option("models", models, "encoder model files (the first is the one alpha is calibrated for)")->required();
  app->add_option("--val", val, "held-out dataset root")->capture_default_str();
  cli::integer(*app, "--frames", frames_per, "frames per trajectory (evenly spaced)")->capture_default_str();
  cli::integer(*app, "--figure-trajectory", figure_trajectory, "which held-out trajectory the figure shows")->capture_default_str();
  cli::number(*app, "--psi", psi, "the keypoint clusters' psi (for alpha)")->capture_default_str();
  app->add_flag("!--no-untrained", untrained, "leave out the untrained encoder (same spec as the first, --seed's weights)");
  cli::seed(*app, untrained_seed, "seed of the untrained encoder");
  cli::out(*app, out, "output directory");
  return cli::run("eval-encoders", *app, argv, [&] {
    std::vector<std::shared_ptr<nets::Net>> nets;
    std::vector<std::string> names;
    for (const auto& m : models) nets.push_back(nets::Net::load(m)), names.push_back(std::filesystem::path(m).stem().string());
    for (std::size_t k = 0; k < nets.size(); ++k)
      if (nets[k]->spec().kind != "encoder") throw std::runtime_error(models[k] + " is a " + nets[k]->spec().kind + ", not an encoder");
    if (untrained) nets.push_back(std::make_shared<nets::Net>(nets[0]->spec(), untrained_seed)), names.push_back("untrained");
    const auto dirs = learning::find_trajectories(val);
    if (dirs.empty()) throw std::runtime_error(val + ": no trajectories");
    std::filesystem::create_directories(out);
    // Frames at each distinct input size (usually one).
    std::map<std::pair<int, int>, learning::FrameSet> sets;
    for (const auto& n : nets) {
      const auto key = std::make_pair(n->spec().input_width, n->spec().input_height);
      if (!sets.count(key)) sets[key] = learning::load_frame_set(dirs, key.first, key.second, 2);
    }
    const learning::FrameSet& any = sets.begin()->second;
    Progress progress("eval-encoders", long(any.trajectories.size()), "trajectories");
    std::vector<std::vector<float>> features;
    for (const auto& n : nets) features.push_back(learning::encode_frames(*n, sets.at({n->spec().input_width, n->spec().input_height})));
    std::vector<double> rho_sum(nets.size(), 0);
    std::vector<std::vector<double>> rho_each(nets.size());
    for (int t = 0; t < int(any.trajectories.size()); ++t) {
      const std::vector<int> frames = learning::trajectory_frames(any, t, frames_per);
      if (frames.size() < 3) continue;
      const std::vector<float> truth = learning::geodesic_matrix(any, frames);
      std::vector<std::vector<float>> mats{truth};
      for (std::size_t k = 0; k < nets.size(); ++k) {
        const auto m = learning::feature_matrix(features[k], nets[k]->spec().outputs, frames);
        // Pairs i < j only: the diagonal and the mirror image would count twice.
        std::vector<float> a, b;
        const std::size_t n = frames.size();
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t j = i + 1; j < n; ++j) a.push_back(truth[i * n + j]), b.push_back(m[i * n + j]);
        rho_each[k].push_back(learning::spearman(a, b));
        mats.push_back(m);
      }
      if (t == figure_trajectory) {
        std::vector<std::string> titles{"ground truth (geodesic m)"};
        for (const auto& nm : names) titles.push_back(nm + " (feature MSE)");
        learning::write_matrices_png(out + "/encoder_distances.png", mats, int(frames.size()), titles);
      }
      progress.update(t + 1);
    }
    progress.finish();
    nlohmann::json j;
    std::printf("| encoder | Spearman rho (mean over %zu held-out trajectories) | min | max |\n|---|---|---|---|\n", rho_each[0].size());
    for (std::size_t k = 0; k < nets.size(); ++k) {
      double s = 0, lo = 1, hi = -1;
      for (double r : rho_each[k]) s += r, lo = std::min(lo, r), hi = std::max(hi, r);
      const double mean = rho_each[k].empty() ? 0 : s / double(rho_each[k].size());
      std::printf("| %s | %.3f | %.3f | %.3f |\n", names[k].c_str(), mean, lo, hi);
      j["spearman"][names[k]] = {{"mean", mean}, {"min", lo}, {"max", hi}, {"trajectories", rho_each[k].size()}};
    }
    // Alpha: match the keypoint clusters' count per trajectory.
    learning::ClusterConfig cc;
    cc.psi = psi;
    double keypoint_clusters = 0, alpha_found = -1;
    int clustered = 0;
    for (const auto& t : any.trajectories)
      if (std::filesystem::exists(t.directory + "/clusters.json"))
        keypoint_clusters += double(learning::trajectory_clusters(t, cc).centre_frame.size()), ++clustered;
    if (clustered > 0) {
      keypoint_clusters /= clustered;
      const int dims = nets[0]->spec().outputs;
      double best_alpha = 0, best_gap = 1e18, best_count = 0;
      std::printf("\nalpha for %s (feature MSE = 2 - 2 cos): keypoint clusters per trajectory %.1f (psi %.2f)\n| alpha | MPM clusters per trajectory |\n|---|---|\n",
                  names[0].c_str(), keypoint_clusters, psi);
      for (double alpha = 0.05; alpha <= 2.0001; alpha += 0.05) {
        double count = 0;
        int used = 0;
        for (std::size_t t = 0; t < any.trajectories.size(); ++t) {
          if (!std::filesystem::exists(any.trajectories[t].directory + "/clusters.json")) continue;
          agent::MpmConfig mc;
          mc.alpha = alpha;
          agent::MemoryProxyMap mpm(mc);
          const int start = any.first[t], end = t + 1 < any.first.size() ? any.first[t + 1] : int(any.size());
          for (int i = start; i < end; ++i)
            mpm.add(Eigen::Map<const Eigen::VectorXf>(features[0].data() + std::size_t(i) * std::size_t(dims), dims));
          count += double(mpm.clusters().size()), ++used;
        }
        count /= std::max(1, used);
        if (std::lround(alpha * 100) % 10 == 0) std::printf("| %.2f | %.1f |\n", alpha, count);
        if (std::abs(count - keypoint_clusters) < best_gap) best_gap = std::abs(count - keypoint_clusters), best_alpha = alpha, best_count = count;
      }
      std::printf("chosen alpha %.2f: %.1f clusters per trajectory against %.1f keypoint clusters\n", best_alpha, best_count,
                  keypoint_clusters);
      j["alpha"] = {{"model", models[0]}, {"alpha", best_alpha}, {"mpm_clusters", best_count}, {"keypoint_clusters", keypoint_clusters}, {"psi", psi}};
      alpha_found = best_alpha;
      std::printf("alpha %.2f goes into %s.json\n", best_alpha, models[0].c_str());
    } else {
      std::printf("no clusters.json under %s: run `feudalnav cluster %s` to calibrate alpha\n", val.c_str(), val.c_str());
    }
    // Each model's record carries its score (and the first its alpha), where `train waynet` and
    // the manifest read them.
    for (std::size_t k = 0; k < models.size(); ++k) {
      const std::string record_file = models[k] + ".json";
      nlohmann::json record = nlohmann::json::object();
      if (std::ifstream in(record_file); in) {
        try {
          record = nlohmann::json::parse(in);
        } catch (const std::exception& e) {
          throw std::runtime_error(record_file + ": not valid JSON (" + e.what() + ")");
        }
      }
      record["spearman_val"] = j["spearman"];
      record["spearman_val_model"] = names[k];
      if (k == 0 && alpha_found >= 0) record["alpha"] = alpha_found, record["alpha_calibration"] = j["alpha"];
      std::ofstream(record_file + ".tmp") << record.dump(2) << "\n";
      std::filesystem::rename(record_file + ".tmp", record_file);
    }
    std::ofstream(out + "/encoders.json") << j.dump(2) << "\n";
    std::printf("wrote %s/encoders.json and %s/encoder_distances.png\n", out.c_str(), out.c_str());
    return 0;
  });
}

}  // namespace
FEUDALNAV_COMMAND("eval-encoders", "score encoders on held-out trajectories (Spearman vs geodesic), calibrate alpha",
                  run_eval_encoders);
}  // namespace fn::tools
