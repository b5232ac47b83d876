#include "learning/train.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/learning/lavn.hpp"

namespace fn::tools {
namespace {

struct Entry {
  std::string summary;
  std::function<int(const std::vector<std::string>&)> run;
};
std::map<std::string, Entry>& subcommands() {
  static std::map<std::string, Entry> m;
  return m;
}

int run_train(const std::vector<std::string>& argv) {
  auto usage = [] {
    std::string s = "usage: feudalnav train SUBCOMMAND [options]   (feudalnav train SUBCOMMAND --help)\n\nsubcommands:\n";
    for (const auto& [name, e] : subcommands()) s += "  " + name + std::string(10 - std::min<std::size_t>(9, name.size()), ' ') + e.summary + "\n";
    return s;
  };
  if (argv.empty() || argv[0] == "--help" || argv[0] == "-h") {
    std::cout << usage();
    return argv.empty() ? 2 : 0;
  }
  const auto it = subcommands().find(argv[0]);
  if (it == subcommands().end()) {
    std::string names, got;
    for (const auto& [name, e] : subcommands()) names += (names.empty() ? "" : ", ") + name;
    for (const auto& a : argv) got += " " + a;
    std::cerr << "feudalnav train: unknown subcommand '" << argv[0] << "' (one of " << names << "); got:" << got << "\n"
              << usage();
    return 2;
  }
  return it->second.run({argv.begin() + 1, argv.end()});
}

}  // namespace

TrainSubcommand::TrainSubcommand(const std::string& name, const std::string& summary,
                                 std::function<int(const std::vector<std::string>&)> run) {
  subcommands()[name] = {summary, std::move(run)};
}

void add_train_options(CLI::App& app, TrainRun& run, const std::string& default_out) {
  run.out = default_out;
  cli::integer(app, "--steps", run.options.steps, "optimiser steps")->capture_default_str();
  cli::integer(app, "--batch", run.options.batch, "samples per step")->capture_default_str();
  cli::number(app, "--lr", run.options.learning_rate, "Adam learning rate")->capture_default_str();
  cli::seed(app, run.options.seed, "fixes the initial weights and every batch");
  cli::integer(app, "--threads", run.threads, "libtorch threads (results are fixed per thread count)")->capture_default_str();
  cli::out(app, run.out, "model file to write (OUT.ckpt holds the checkpoint, OUT.log the log, OUT.json the record)");
  app.add_flag("--restart", run.restart, "start again even if OUT.ckpt exists");
}

std::unique_ptr<Progress> start_training(TrainRun& run, const std::string& what, std::ofstream& log) {
  if (run.options.steps < 1) throw UsageError("--steps must be at least 1");
  if (run.options.batch < 2) throw UsageError("--batch must be at least 2");
  if (run.threads < 1) throw UsageError("--threads must be at least 1");
  nets::set_torch_threads(run.threads);
  const std::filesystem::path out(run.out);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  run.options.checkpoint = run.out + ".ckpt";
  if (run.restart) std::filesystem::remove(run.options.checkpoint);
  if (std::filesystem::exists(run.options.checkpoint))
    std::cerr << "train: resuming from " << run.options.checkpoint << " (--restart to start again)\n";
  run.options.checkpoint_every = std::max(50, run.options.steps / 20);
  run.options.report_every = std::max(10, std::min(100, run.options.steps / 100));
  // A resumed run continues its log; a fresh one (--restart, or no checkpoint) starts it anew.
  const bool resuming = std::filesystem::exists(run.options.checkpoint);
  log.open(run.out + ".log", resuming ? std::ios::app : std::ios::trunc);
  log << "# " << what << ":";
  for (const auto& a : run.argv) log << " " << a;
  log << "\n";
  auto progress = std::make_unique<Progress>("train " + what, run.options.steps, "steps");
  Progress* bar = progress.get();
  run.options.resumed = [&run](int step) { run.resumed_from = step; };
  run.options.progress = [bar, &log](int step, double loss) {
    char note[64];
    std::snprintf(note, sizeof note, "loss %.4f", loss);
    bar->update(step, note);
    log << "step " << step << " loss " << loss << "\n" << std::flush;
  };
  return progress;
}

void write_record(const TrainRun& run, double seconds, nlohmann::json extra) {
  std::string command = "feudalnav";
  for (const auto& a : run.argv) command += " " + a;
  extra["command"] = command;
  extra["seed"] = run.options.seed;
  extra["steps"] = run.options.steps;
  extra["batch"] = run.options.batch;
  extra["learning_rate"] = run.options.learning_rate;
  extra["threads"] = run.threads;
  extra["training_seconds"] = std::round(seconds);
  extra["resumed_from_step"] = run.resumed_from;
  extra["size_bytes"] = std::filesystem::exists(run.out) ? std::filesystem::file_size(run.out) : 0;
  const std::string file = run.out + ".json", tmp = file + ".tmp";
  std::ofstream(tmp) << extra.dump(2) << "\n";
  std::filesystem::rename(tmp, file);
}

std::vector<std::string> dataset_dirs(const std::string& root) {
  auto dirs = learning::find_trajectories(root);
  if (dirs.empty()) throw std::runtime_error(root + ": no trajectories (traj_*/worker_graph.json); run feudalnav collect");
  return dirs;
}

}  // namespace fn::tools

FEUDALNAV_COMMAND("train", "train the encoder, every WayNet variant or the BC baseline on demonstrations",
                  fn::tools::run_train);
