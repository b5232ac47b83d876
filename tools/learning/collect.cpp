// `feudalnav collect`: the scripted demonstrator (learning/src/
// demonstrator.cpp) over a split's houses, in parallel, into the LAVN layout:
// OUT/Virtual/FeudalNav/traj_<house>[_<pass>]/. Resumes: a trajectory whose
// worker_graph.json exists is kept; an interrupted one is recorded again.
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/sim/house_generator.hpp"
#include "feudalnav/learning/waynet_frames.hpp"
#include "feudalnav/learning/demonstrator.hpp"
#include "feudalnav/learning/waynet_learner.hpp"
#include "feudalnav/framework/progress.hpp"

namespace fn::tools {
namespace {

int run_collect(const std::vector<std::string>& argv) {
  learning::DemonstratorConfig c;
  std::string split = "train", out = "data/demos";
  int trajectories = 120, threads = 0;  // 0 = cores
  std::uint64_t seed = 1;
  auto app = cli::make_app("collect",
                           "Records demonstrations with the scripted demonstrator: on each house of the split it\n"
                           "visits as many rooms as it can within the action budget, clicking where a person would\n"
                           "(worker-grid clicks) and marking a landmark in each new room. Writes the LAVN layout:\n"
                           "OUT/Virtual/FeudalNav/traj_<house>/{worker_graph.json, rgb_NNNNN.jpg, depth_NNNNN.png}.\n"
                           "Trajectory k is on house k mod (split size). Finished trajectories are kept on a rerun.");
  app->add_option("--split", split, "house split (train, val, test)")->capture_default_str();
  cli::integer(*app, "--trajectories", trajectories, "trajectories to record")->capture_default_str();
  cli::integer(*app, "--max-actions", c.max_actions, "actions per trajectory")->capture_default_str();
  cli::integer(*app, "--width", c.width, "image width")->capture_default_str();
  cli::integer(*app, "--height", c.height, "image height")->capture_default_str();
  app->add_option("--action-noise", c.action_noise,
                  "DART-style disturbances: probability that a click's actions are another cell's (the frame keeps\n"
                  "the click); for WayNet training data, not behaviour cloning")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  std::string dagger, encoder = "models/hlm-encoder.pt";
  double alpha = -1;
  app->add_option("--dagger", dagger,
                  "DAgger: this WayNet drives the rollout (each frame's actions are its click's with probability\n"
                  "1 - beta) while every frame keeps the demonstrator's click as its label; train houses only");
  app->add_option("--beta", c.expert_share, "DAgger: probability that the demonstrator's actions are executed")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app->add_option("--takeover", c.takeover_after_spins,
                  "DAgger: the demonstrator drives once the learner's frames have left the agent where it was\n"
                  "(turned on the spot, or into a wall) this many times in a row, until it walks again (0: never)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_option("--encoder", encoder, "DAgger, map variants: the high-level manager's encoder")->capture_default_str();
  cli::number(*app, "--alpha", alpha, "DAgger, map variants: memory proxy map alpha (default: ENCODER.json's)");
  cli::threads(*app, threads);
  cli::seed(*app, seed, "fixes every trajectory's start, route and clicks");
  cli::out(*app, out, "dataset root");
  return cli::run("collect", *app, argv, [&] {
    if (trajectories < 1) throw UsageError("--trajectories must be at least 1");
    if (c.max_actions < 1) throw UsageError("--max-actions must be at least 1");
    if (!dagger.empty() && split != "train")
      throw UsageError("--dagger rolls out on train houses only (--split train): val and test stay unseen");
    if (dagger.empty() && (app->count("--beta") || app->count("--alpha")))
      throw UsageError("--beta and --alpha are DAgger's: give --dagger MODEL");
    std::shared_ptr<const nets::Net> waynet, enc;
    if (!dagger.empty()) {
      nets::set_torch_threads(1);  // one rollout a thread; the workers own the cores
      waynet = nets::Net::load(dagger);
      if (waynet->spec().kind != "waynet") throw UsageError("--dagger " + dagger + " is a " + waynet->spec().kind + ", not a WayNet");
      if (nets::variant_has_map(waynet->spec().variant)) {
        enc = nets::Net::load(encoder);
        if (alpha < 0) alpha = learning::calibrated_alpha(encoder);
        if (alpha < 0) throw UsageError("no --alpha and " + encoder + ".json has none: run eval-encoders or give --alpha");
      }
    }
    const int houses = sim::split_size(split);
    const std::string root = out + "/Virtual/FeudalNav";
    std::filesystem::create_directories(root);
    struct Job {
      std::string spec, dir;
      std::uint64_t seed;
    };
    std::vector<Job> jobs;
    int kept = 0;
    for (int k = 0; k < trajectories; ++k) {
      const int house = k % houses, pass = k / houses;
      char name[64];
      std::snprintf(name, sizeof name, "%s_%03d", split.c_str(), house);
      std::string dir = root + "/" + learning::trajectory_dir_name(name) + (pass ? "_" + std::to_string(pass + 1) : "");
      if (std::filesystem::exists(dir + "/worker_graph.json")) {
        ++kept;
        continue;
      }
      jobs.push_back({"gen:" + split + "/" + std::to_string(house), dir, seed * 1000003ULL + std::uint64_t(k)});
    }
    if (kept) std::cerr << "collect: " << counted(std::size_t(kept), "trajectory", "trajectories") << " already recorded in " << root << ", kept\n";
    Progress progress("collect", long(jobs.size()) * c.max_actions, "actions");
    std::atomic<std::size_t> next{0};
    std::atomic<long> frames{0}, actions{0}, rooms{0}, visited{0}, learner_frames{0}, takeovers{0};
    std::atomic<int> failures{0};
    std::mutex log_mutex;
    std::ofstream log(out + "/collect.log", std::ios::app);
    auto worker = [&] {
      for (std::size_t j; (j = next++) < jobs.size();) {
        try {
          std::filesystem::remove_all(jobs[j].dir);  // an interrupted trajectory starts again
          learning::LearnerClick learner;
          std::shared_ptr<learning::WayNetLearner> net_learner;
          if (waynet) {
            net_learner = std::make_shared<learning::WayNetLearner>(waynet, enc, alpha);
            learner = [net_learner](const sim::RgbdFrame& f) {
              return net_learner->click(f.rgb.data(), f.depth.data(), f.width, f.height);
            };
          }
          const auto s = learning::demonstrate(jobs[j].spec, jobs[j].dir, jobs[j].seed, c, learner);
          learner_frames += s.learner_frames;
          takeovers += s.takeovers;
          frames += s.frames, actions += s.actions, rooms += s.rooms, visited += s.rooms_visited;
          char line[256];
          std::snprintf(line, sizeof line, "%s: %d frames, %d actions, %d/%d rooms, %.1f m, %d frames driven by the learner, %d takeovers",
                        jobs[j].dir.c_str(), s.frames, s.actions, s.rooms_visited, s.rooms, s.path_length, s.learner_frames,
                        s.takeovers);
          {
            std::lock_guard<std::mutex> lock(log_mutex);
            log << line << "\n" << std::flush;
          }
          progress.advance(c.max_actions, std::to_string(frames.load()) + " frames, rooms " + std::to_string(visited.load()) +
                                              "/" + std::to_string(rooms.load()));
        } catch (const std::exception& e) {
          ++failures;
          progress.print(std::string("collect: ") + jobs[j].spec + ": " + e.what());
        }
      }
    };
    const int workers = cli::thread_count(threads);
    std::vector<std::thread> pool;
    for (int i = 0; i < workers; ++i) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    progress.finish();
    const double secs = progress.elapsed_seconds();
    std::printf("collect: %s, %ld frames, %ld actions, rooms visited %ld of %ld, %.1f frames/s (%s) -> %s\n",
                counted(jobs.size() - std::size_t(failures.load()), "trajectory", "trajectories").c_str(), frames.load(), actions.load(), visited.load(), rooms.load(),
                secs > 0 ? frames.load() / secs : 0.0, counted(std::size_t(workers), "thread").c_str(), root.c_str());
    if (waynet) {
      std::printf("collect: DAgger, %ld of %ld frames driven by %s (beta %.3f), %ld takeovers\n", learner_frames.load(),
                  frames.load(), dagger.c_str(), c.expert_share, takeovers.load());
      // The round's record, for train waynet's model record and the manifest.
      const nlohmann::json record = {{"dagger", dagger}, {"beta", c.expert_share}, {"encoder", enc ? encoder : ""},
                                     {"alpha", alpha}, {"seed", seed}, {"trajectories", trajectories},
                                     {"takeover", c.takeover_after_spins}, {"takeovers", takeovers.load()},
                                     {"split", split}};
      std::ofstream(out + "/dagger.json") << record.dump(2) << "\n";
    }
    return failures ? 1 : 0;
  });
}

}  // namespace
FEUDALNAV_COMMAND("collect", "record demonstrations with the scripted demonstrator (LAVN layout)", run_collect);
}  // namespace fn::tools
