// `feudalnav train bc`: the paper's behaviour-cloning baseline, a ResNet-18 on
// RGB-D feeding a GRU, trained on the same demonstrations as WayNet to make
// the demonstrator's choice at each recorded observation. A choice is the
// worker-grid cell of the click (turn left then forward, forward, turn right
// then forward, turn left, turn right): exactly the actions the demonstration
// took from that observation. Windows of consecutive observations teach the
// GRU from a zero state, as an episode starts. With --val it reports the
// held-out share of choices made as the demonstrator made them.
#include <cstdio>

#include "feudalnav/actors/agent/worker_grid.hpp"
#include "cli/cli.hpp"
#include "learning/train.hpp"
#include "feudalnav/learning/dataset.hpp"

namespace fn::tools {
namespace {

/// The demonstrator's choice at every frame (-1 where it clicked the idle cell).
std::vector<int> choices_of(const learning::FrameSet& set) {
  std::vector<int> c(set.size());
  for (std::size_t i = 0; i < set.size(); ++i)
    c[i] = agent::grid_choice(set.click[2 * i] * float(set.image_width), set.click[2 * i + 1] * float(set.image_height),
                              set.image_width, set.image_height);
  return c;
}

/// Frames from which `window` consecutive frames stay in one trajectory.
std::vector<int> window_starts(const learning::FrameSet& set, int window) {
  std::vector<int> starts;
  for (std::size_t t = 0; t < set.first.size(); ++t) {
    const int first = set.first[t];
    const int end = t + 1 < set.first.size() ? set.first[t + 1] : int(set.size());
    for (int s = first; s + window <= end; ++s) starts.push_back(s);
  }
  return starts;
}

/// Runs the GRU along each held-out trajectory from its start, as in an
/// episode, and counts the arg-max choices that equal the demonstrator's.
std::pair<double, int> held_out_agreement(const nets::Net& net, const learning::FrameSet& set, const std::vector<int>& labels) {
  const nets::NetSpec& s = net.spec();
  std::vector<float> input(std::size_t(s.input_channels()) * set.plane()), hidden(std::size_t(s.hidden)),
      scores(std::size_t(s.outputs));
  int agree = 0, scored = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (std::find(set.first.begin(), set.first.end(), int(i)) != set.first.end()) std::fill(hidden.begin(), hidden.end(), 0.0f);
    learning::fill_variant(set, s.variant, {int(i)}, input.data());
    net.step(input.data(), hidden.data(), scores.data());
    if (labels[i] < 0) continue;
    agree += int(std::max_element(scores.begin(), scores.end()) - scores.begin()) == labels[i];
    ++scored;
  }
  return {scored ? double(agree) / scored : 0.0, scored};
}

int run_train_bc(const std::vector<std::string>& argv) {
  TrainRun run;
  run.argv = {"train", "bc"};
  run.argv.insert(run.argv.end(), argv.begin(), argv.end());
  nets::NetSpec spec;
  spec.kind = "bc", spec.variant = "rgbd", spec.width = 16, spec.input_width = 96, spec.input_height = 72;
  spec.outputs = agent::kGridChoices, spec.hidden = 128;
  std::string data = "data/demos", val = "data/demos-val";
  int window = 16;
  run.options.steps = 3000, run.options.batch = 8, run.options.learning_rate = 1e-3;
  auto app = cli::make_app("train bc", "Trains the behaviour-cloning baseline (ResNet-18 + GRU) on the demonstrations' choices.");
  app->add_option("--variant", spec.variant, "input: rgb or rgbd")->capture_default_str()->check(CLI::IsMember({"rgb", "rgbd"}));
  app->add_option("--data", data, "dataset root (LAVN layout)")->capture_default_str();
  app->add_option("--val", val, "held-out dataset root to score on ('' = none)")->capture_default_str();
  cli::integer(*app, "--window", window, "consecutive observations per training sequence")->capture_default_str();
  cli::integer(*app, "--hidden", spec.hidden, "GRU state size")->capture_default_str();
  cli::integer(*app, "--width", spec.width, "ResNet-18 first-stage channels")->capture_default_str();
  cli::integer(*app, "--input-width", spec.input_width, "input width, pixels")->capture_default_str();
  cli::integer(*app, "--input-height", spec.input_height, "input height, pixels")->capture_default_str();
  add_train_options(*app, run, "models/bc.pt");
  app->get_option("--batch")->description("sequences per step (each --window observations)");
  return cli::run("train bc", *app, argv, [&] {
    spec.check();
    if (window < 1 || window > 1000) throw UsageError("--window must be in [1, 1000], got " + std::to_string(window));
    nets::set_torch_threads(std::max(1, run.threads));
    const auto dirs = dataset_dirs(data);
    Progress loading("load frames", 1, "frames");
    learning::FrameSet set = learning::load_frame_set(dirs, spec.input_width, spec.input_height, 2, [&](long d, long t) {
      loading.set_total(t), loading.update(d);
    });
    loading.finish(std::to_string(set.size()) + " frames of " + std::to_string(dirs.size()) + " trajectories");
    const std::vector<int> labels = choices_of(set);
    const std::vector<int> starts = window_starts(set, window);
    if (starts.size() < 2)
      throw UsageError(data + ": no trajectory has " + std::to_string(window) + " frames (lower --window)");
    std::ofstream log;
    auto bar = start_training(run, "bc " + spec.variant, log);
    nets::Net net(spec, run.options.seed);
    const auto fill = [&](const std::vector<int>& rows, float* out) { learning::fill_variant(set, spec.variant, rows, out); };
    const double loss = nets::train_bc(net, fill, labels, starts, window, run.options);
    net.save(run.out);
    bar->finish();
    const double seconds = bar->elapsed_seconds();
    std::vector<int> counts(std::size_t(agent::kGridChoices), 0);
    for (int l : labels)
      if (l >= 0) ++counts[std::size_t(l)];
    nlohmann::json record = {{"kind", "bc"},
                             {"variant", spec.variant},
                             {"data", data},
                             {"trajectories", dirs.size()},
                             {"frames", set.size()},
                             {"choices", counts},
                             {"window", window},
                             {"final_loss", loss},
                             {"samples_per_second", run.samples_per_second(seconds, run.options.batch * window)},
                             {"spec", {{"width", spec.width}, {"input", {spec.input_width, spec.input_height}}, {"hidden", spec.hidden}}}};
    std::printf("train bc: %s -> %s, final loss %.4f, %.0f s\n", spec.variant.c_str(), run.out.c_str(), loss, seconds);
    if (!val.empty()) {
      const auto vdirs = dataset_dirs(val);
      const learning::FrameSet vset = learning::load_frame_set(vdirs, spec.input_width, spec.input_height, 2);
      const std::vector<int> vlabels = choices_of(vset);
      const auto [agreement, frames] = held_out_agreement(net, vset, vlabels);
      // The most common training choice, always: the score to beat.
      const int common = int(std::max_element(counts.begin(), counts.end()) - counts.begin());
      int same = 0;
      for (int l : vlabels) same += l == common;
      const double guess = frames ? double(same) / frames : 0.0;
      std::printf("held out (%d frames of %zu trajectories): the demonstrator's choice %.1f %% (always the commonest: %.1f %%)\n",
                  frames, vdirs.size(), 100 * agreement, 100 * guess);
      record["val"] = {{"data", val}, {"frames", frames}, {"same_choice", agreement}, {"commonest_choice_guess", guess}};
    }
    write_record(run, seconds, record);
    return 0;
  });
}

TrainSubcommand bc_command("bc", "the behaviour-cloning baseline (ResNet-18 + GRU)", run_train_bc);

}  // namespace
}  // namespace fn::tools
