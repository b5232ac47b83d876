// What the `feudalnav train` subcommands share: the training options every
// model takes (steps, batch, learning rate, seed, threads, checkpoints), a
// progress bar and log wired to the trainer's reports, and the model's
// record (model.pt.json: command, data, seed, time, scores) that the manifest
// in models/ is made from.
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "feudalnav/nets/train.hpp"
#include "feudalnav/framework/progress.hpp"

namespace fn::tools {

struct TrainRun {
  nets::TrainOptions options;
  int threads = 1;            ///< libtorch intra-op threads
  std::string out;            ///< the model file
  bool restart = false;       ///< ignore an existing checkpoint
  std::vector<std::string> argv;  ///< the command, for the record
  int resumed_from = 0;       ///< the checkpoint's step this process started after (0 = fresh)
  /// Samples per second of this process's steps (`per_step` samples each).
  double samples_per_second(double seconds, int per_step) const {
    return (options.steps - resumed_from) * double(per_step) / std::max(1e-9, seconds);
  }
};

/// Adds --steps, --batch, --lr, --seed, --threads, --out, --restart.
void add_train_options(CLI::App& app, TrainRun& run, const std::string& default_out);

/// Sets threads, the checkpoint (OUT.ckpt) and the progress/log callbacks;
/// returns the progress bar (keep it alive while training).
std::unique_ptr<Progress> start_training(TrainRun& run, const std::string& what, std::ofstream& log);

/// Writes OUT.json: the command, the options, `extra` (data, scores), and the
/// training time of this process (resumed_from_step says how many steps an
/// earlier, interrupted run did).
void write_record(const TrainRun& run, double seconds, nlohmann::json extra);

/// The trajectory directories under a dataset root; throws if there are none.
std::vector<std::string> dataset_dirs(const std::string& root);

/// Runs `train SUBCOMMAND ...` subcommands registered by learn_train_*.cpp.
struct TrainSubcommand {
  TrainSubcommand(const std::string& name, const std::string& summary,
                  std::function<int(const std::vector<std::string>&)> run);
};

}  // namespace fn::tools
