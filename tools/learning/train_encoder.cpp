// `feudalnav train encoder`: the high-level manager's encoder, trained
// self-supervised on the demonstrations' keypoint clusters (positives: two
// frames of one cluster; no augmentations) with SMoG-style instance + group
// contrast (the paper's choice) or MoCo-style instance contrast (a baseline).
// `feudalnav eval encoders` scores it on held-out trajectories.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "cli/cli.hpp"
#include "learning/train.hpp"
#include "feudalnav/learning/clusters.hpp"
#include "feudalnav/learning/dataset.hpp"

namespace fn::tools {
namespace {

int run_train_encoder(const std::vector<std::string>& argv) {
  TrainRun run;
  run.argv = {"train", "encoder"};
  run.argv.insert(run.argv.end(), argv.begin(), argv.end());
  nets::NetSpec spec;
  spec.kind = "encoder", spec.variant = "rgb", spec.width = 16, spec.input_width = 64, spec.input_height = 48, spec.outputs = 64;
  nets::ContrastiveOptions c;
  std::string data = "data/demos";
  double psi = 0.71;
  int data_threads = 2;
  run.options.steps = 3000, run.options.batch = 64, run.options.learning_rate = 1e-3;
  auto app = cli::make_app("train encoder",
                           "Trains the high-level manager's encoder on the clusters of DATA's trajectories (run\n"
                           "`feudalnav cluster DATA` first; only clustered trajectories are used).");
  app->add_option("--data", data, "dataset root (LAVN layout)")->capture_default_str();
  app->add_option("--method", c.method, "smog (instance + group contrast, momentum grouping) or moco")
      ->capture_default_str()->check(CLI::IsMember({"smog", "moco"}));
  cli::number(*app, "--psi", psi, "the clusters' psi (which clusters.json to use)")->capture_default_str();
  cli::integer(*app, "--width", spec.width, "ResNet-18 first-stage channels")->capture_default_str();
  cli::integer(*app, "--input-width", spec.input_width, "input width, pixels")->capture_default_str();
  cli::integer(*app, "--input-height", spec.input_height, "input height, pixels")->capture_default_str();
  cli::integer(*app, "--features", spec.outputs, "feature dimension")->capture_default_str();
  cli::number(*app, "--temperature", c.temperature, "contrastive temperature")->capture_default_str();
  cli::integer(*app, "--groups", c.groups, "smog: group features")->capture_default_str();
  add_train_options(*app, run, "models/hlm-encoder.pt");
  return cli::run("train encoder", *app, argv, [&] {
    spec.check();
    learning::ClusterConfig cc;
    cc.psi = psi;
    std::vector<std::string> dirs;
    for (const auto& d : dataset_dirs(data))
      if (std::filesystem::exists(d + "/clusters.json")) dirs.push_back(d);
    if (dirs.empty()) throw std::runtime_error(data + ": no trajectory has clusters.json; run `feudalnav cluster " + data + "` first");
    Progress loading("load frames", 1, "frames");
    learning::FrameSet set = learning::load_frame_set(dirs, spec.input_width, spec.input_height, data_threads,
                                                      [&](long done, long total) { loading.set_total(total), loading.update(done); });
    loading.finish(std::to_string(set.size()) + " frames of " + std::to_string(dirs.size()) + " trajectories");
    // Cluster members, globally indexed.
    std::vector<std::vector<int>> members;
    std::vector<int> cluster_of(set.size());
    for (std::size_t t = 0; t < set.trajectories.size(); ++t) {
      const auto cl = learning::trajectory_clusters(set.trajectories[t], cc);
      const int base = int(members.size());
      members.resize(members.size() + cl.centre_frame.size());
      for (std::size_t f = 0; f < cl.cluster_of_frame.size(); ++f) {
        const int global = set.first[t] + int(f);
        cluster_of[std::size_t(global)] = base + cl.cluster_of_frame[f];
        members[std::size_t(base + cl.cluster_of_frame[f])].push_back(global);
      }
    }
    std::vector<int> anchors;
    for (std::size_t i = 0; i < set.size(); ++i)
      if (members[std::size_t(cluster_of[i])].size() >= 2) anchors.push_back(int(i));
    std::cerr << "train encoder: " << members.size() << " clusters, " << anchors.size() << " frames in clusters of 2 or more\n";
    if (anchors.size() < 2) throw std::runtime_error("fewer than 2 frames have a positive: collect or cluster more");
    std::ofstream log;
    auto bar = start_training(run, "encoder (" + c.method + ")", log);
    nets::Net net(spec, run.options.seed);
    const auto fill = [&](const std::vector<int>& rows, float* out) { learning::fill_variant(set, spec.variant, rows, out); };
    const auto positive = [&](int row, std::mt19937_64& rng) {
      const auto& m = members[std::size_t(cluster_of[std::size_t(row)])];
      std::uniform_int_distribution<std::size_t> pick(0, m.size() - 2);
      std::size_t k = pick(rng);
      if (m[k] == row) k = m.size() - 1;  // any member but the anchor itself
      return m[k];
    };
    const double loss = nets::train_encoder(net, int(set.size()), fill, positive, run.options, c, anchors);
    net.save(run.out);
    bar->finish();
    const double seconds = bar->elapsed_seconds();
    nlohmann::json record = {{"kind", "encoder"},
                             {"method", c.method},
                             {"data", data},
                             {"trajectories", dirs.size()},
                             {"frames", set.size()},
                             {"clusters", members.size()},
                             {"psi", psi},
                             {"final_loss", loss},
                             {"samples_per_second", run.samples_per_second(seconds, run.options.batch)},
                             {"spec", {{"width", spec.width}, {"input", {spec.input_width, spec.input_height}}, {"features", spec.outputs}}}};
    std::printf("train encoder: %s -> %s, final loss %.4f, %.0f s, %.0f samples/s\n", c.method.c_str(), run.out.c_str(), loss,
                seconds, record["samples_per_second"].get<double>());
    write_record(run, seconds, record);
    return 0;
  });
}

TrainSubcommand encoder_command("encoder", "the high-level manager's encoder (SMoG-style or MoCo-style)", run_train_encoder);

}  // namespace
}  // namespace fn::tools
