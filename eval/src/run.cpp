// The benchmark run behind `feudalnav bench CONFIG` and Python's
// feudalnav.bench: every graph of a config on the same NRNS episodes, results
// streamed to OUT/results.jsonl as they finish, resumed after a kill, then the
// table, chart, maps and videos.
#include "feudalnav/eval/run.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "feudalnav/eval/config.hpp"
#include "feudalnav/eval/episodes.hpp"
#include "feudalnav/eval/manifest.hpp"
#include "feudalnav/eval/maps.hpp"
#include "feudalnav/eval/progress.hpp"
#include "feudalnav/eval/report.hpp"
#include "feudalnav/eval/results.hpp"
#include "feudalnav/eval/reuse.hpp"
#include "feudalnav/eval/shard.hpp"
#include "feudalnav/framework/executor.hpp"
#include "feudalnav/framework/graph_settings.hpp"
#include "feudalnav/framework/usage_error.hpp"

namespace fn::eval {
namespace {
namespace fs = std::filesystem;

const char* const kTrajectoryActor = "bench_trajectory";

/// OUT/recordings/NAME.mcap, or NAME-2.mcap ... when a resumed run recorded before.
std::string recording_path(const fs::path& out, const std::string& name) {
  const fs::path dir = out / "recordings";
  fs::create_directories(dir);
  fs::path p = dir / (name + ".mcap");
  for (int n = 2; fs::exists(p); ++n) p = dir / (name + "-" + std::to_string(n) + ".mcap");
  return p.string();
}

/// The actor of `type` in the graph; throws at the config's graph entry when it has none.
ActorSpec& actor_of_type(GraphSpec& g, const BenchGraph& entry, const std::string& type, const std::string& why) {
  for (auto& a : g.actors)
    if (a.type == type) return a;
  throw GraphError({{entry.where, "graph " + entry.file + " has no " + type + " actor", why}});
}

/// A graph of the benchmark as it runs: the config's overrides applied, the
/// simulator on the benchmark's episodes, and the trajectory logger when maps
/// or videos are wanted.
GraphSpec load_bench_graph(const BenchGraph& entry, const std::string& episodes, int draw_below) {
  GraphSpec g = load_graph_file(entry.file);
  for (const auto& [key, value] : entry.set)
    if (const std::string why = set_actor_param(g, key, value); !why.empty())
      throw GraphError({{value.where, "'set' " + key + ": " + why, "name one of the graph's actors"}});
  ActorSpec& sim = actor_of_type(g, entry, "ImageGoalSim", "bench runs NRNS episodes through the simulator");
  ParamValue ep;
  ep.scalar = episodes;
  ep.where = entry.where;
  sim.params["episodes"] = ep;
  const std::string sim_name = sim.name;  // `sim` dangles once g.actors grows below
  actor_of_type(g, entry, "ImageGoalJudge", "bench needs the judge's success and SPL");
  if (draw_below > 0) {
    ActorSpec log;
    log.name = kTrajectoryActor;
    log.type = "TrajectoryLog";
    log.clock.on = "ground_truth";
    ParamValue below;
    below.scalar = std::to_string(draw_below);
    log.params["episodes_below"] = below;
    g.actors.push_back(log);
    ConnectionSpec c;
    c.from = PortRef{sim_name, "ground_truth", {}};
    c.to = PortRef{kTrajectoryActor, "ground_truth", {}};
    c.transport = g.transport;
    g.connections.push_back(c);
  }
  validate_graph(g);
  return g;
}

/// Holds OUT/.lock for the life of the run: two benches must not append to one results file.
class OutputLock {
 public:
  explicit OutputLock(const std::string& dir) {
    const std::string path = dir + "/.lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot create " + path);
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
      throw std::runtime_error("another feudalnav bench is writing " + dir + " (wait for it, or use another --out)");
  }
  ~OutputLock() { ::close(fd_); }

 private:
  int fd_ = -1;
};

/// Where the trajectory, map and video of one graph's episode go.
struct EpisodeFiles {
  fs::path trajectory, map, video;
};
EpisodeFiles episode_files(const std::string& out, const std::string& graph, std::uint64_t episode,
                           const std::string& category) {
  const std::string stem = "episode-" + std::to_string(episode) + "-" + category;
  return {trajectory_path(out, graph, episode, category), fs::path(out) / "maps" / graph / (stem + ".png"),
          fs::path(out) / "videos" / graph / (stem + ".mp4")};
}

/// Writes a file whole or not at all (tmp + rename), so a kill leaves no torn trajectory.
void write_atomically(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
  }
  fs::rename(tmp, path);
}

}  // namespace

BenchRun run_benchmark(const BenchRunOptions& o) {
  BenchConfig cfg = load_bench_config(o.config, o.per_category);
  if (o.threads >= 0) cfg.threads = o.threads;
  if (o.pipelines >= 0) cfg.pipelines = o.pipelines;
  if (o.maps >= 0) cfg.map_episodes = o.maps;
  if (o.videos >= 0) cfg.video_episodes = o.videos;
  const Shard shard = resolve_shard(o.shard, o.shard_count, [](const char* name) { return std::getenv(name); });
  std::string out = o.out.empty() ? cfg.out : o.out;
  if (o.out.empty() && shard.count > 1)
    out += "/shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count);

  const int draw_below = std::max(cfg.map_episodes, cfg.video_episodes);

  // Every graph loads and validates before anything runs (or an episode set is made).
  std::vector<GraphSpec> graphs;
  std::vector<Diagnostic> problems;
  for (const auto& entry : cfg.graphs) {
    try {
      graphs.push_back(load_bench_graph(entry, cfg.episodes_dir, draw_below));
    } catch (const GraphError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!problems.empty()) throw GraphError(problems);

  ensure_episode_set(cfg.episodes_dir, cfg.episodes_make);
  Resources episode_resources;
  const auto episodes = load_episode_set(episode_resources, cfg.episodes_dir, cfg.per_category);

  fs::create_directories(out);
  OutputLock lock(out);
  for (const auto& pair : parse_compare(o.compare, cfg.graphs, cfg.seed_groups)) cfg.compare.push_back(pair);
  const BenchManifest manifest = make_manifest(cfg, graphs, shard, episode_set_digest(*episodes, cfg.per_category));
  BenchManifest before;
  if (read_manifest(out, before)) {
    std::string diff = identity_difference(before, manifest);
    const std::string added = identity_additions(before, manifest);
    if (!diff.empty() && diff == added) {
      // An older feudalnav wrote it, before these fields were recorded: the rest agrees, so the run
      // is taken as the same, as that version took it, and they are recorded from now on.
      std::cerr << "bench: " << out << "/bench.json has no " << added << " (an older feudalnav wrote it); "
                << "recording them from now on\n";
      diff.clear();
    }
    if (!diff.empty())
      throw std::runtime_error(out + " holds results of another benchmark (differs in: " + diff +
                               "); use another --out, or delete it to start afresh");
    if (before.shard.index != shard.index || before.shard.count != shard.count)
      throw std::runtime_error(out + " holds shard " + std::to_string(before.shard.index) + "/" +
                               std::to_string(before.shard.count) + ", not " + std::to_string(shard.index) + "/" +
                               std::to_string(shard.count));
  }
  // Which builds wrote these results: a rebuilt binary may resume (the lines it adds are its own),
  // but says so, and the directory remembers, so that a merge can refuse to mix builds.
  BenchManifest written = manifest;
  written.builds = before.builds;
  if (std::find(written.builds.begin(), written.builds.end(), this_build()) == written.builds.end()) {
    if (!before.builds.empty())
      std::cerr << "bench: " << out << " was written by another feudalnav build (" << before.builds.back()
                << "; this one is " << this_build() << "): its finished episodes are kept, so its results will "
                << "come from both (bench --merge then needs --allow-mixed-builds)\n";
    written.builds.push_back(this_build());
  }
  write_manifest(out, written);
  const std::string results_path = out + "/results.jsonl";
  auto latest = latest_records(read_results(results_path, true));

  // The same episodes (ids, seeds) for every graph and on every shard.
  const int total = 6 * cfg.per_category;
  std::vector<EpisodeInfo> all = make_episodes(total, cfg.seed);
  for (auto& e : all) e.spec = std::to_string(e.id);
  auto category_of = [&](std::uint64_t e) {
    const auto& c = (*episodes)[std::size_t(e)].category;
    return c ? c->name() : std::string("unknown");
  };
  ResultsAppender appender(results_path);
  std::vector<std::uint64_t> seeds;
  for (const auto& e : all) seeds.push_back(e.seed);
  for (const std::string& dir : o.reuse) {
    const ReusePlan plan = plan_reuse(dir, manifest, graphs, *episodes, seeds,
                                      [&](std::uint64_t e) { return shard.owns(e); }, out);
    for (const auto& [from, to] : plan.trajectories)  // before the lines that mark their episodes done
      if (!fs::exists(to)) {
        fs::create_directories(to.parent_path());
        const fs::path tmp = to.string() + ".tmp";
        fs::copy_file(from, tmp, fs::copy_options::overwrite_existing);
        fs::rename(tmp, to);
      }
    std::size_t taken = 0;
    for (const BenchRecord& r : plan.records) {
      const auto it = latest.find({r.graph, r.episode});
      if (it != latest.end() && it->second.status == "ok") continue;  // this run has it already
      appender.append(r);
      latest[{r.graph, r.episode}] = r;
      ++taken;
    }
    auto joined = [](const std::vector<std::string>& v) {
      std::string s;
      for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
      return s;
    };
    std::cerr << "bench: reused " << counted(taken, "finished episode") << " of " << dir;
    if (!plan.graphs.empty())
      std::cerr << " (" << joined(plan.graphs) << "; episodes below " << plan.episodes << ")";
    if (!plan.not_taken.empty()) std::cerr << "; not from " << joined(plan.not_taken);
    std::cerr << "\n";
  }
  // A map or video wanted now, of an episode that ran without the trajectory logger.
  auto needs_trajectory = [&](const std::string& graph, std::uint64_t e) {
    if (e >= std::uint64_t(draw_below)) return false;
    const EpisodeFiles f = episode_files(out, graph, e, category_of(e));
    const bool want = (e < std::uint64_t(cfg.map_episodes) && !fs::exists(f.map)) ||
                      (e < std::uint64_t(cfg.video_episodes) && !fs::exists(f.video));
    return want && !fs::exists(f.trajectory);
  };
  std::vector<std::vector<EpisodeInfo>> pending(graphs.size());
  std::size_t to_run = 0, resumed = 0, redraws = 0;
  std::vector<std::string> names;
  for (const auto& g : cfg.graphs) names.push_back(g.name);
  for (std::size_t gi = 0; gi < graphs.size(); ++gi)
    for (const auto& e : all) {
      if (!shard.owns(e.id)) continue;
      const auto it = latest.find({names[gi], e.id});
      const bool done = it != latest.end() && it->second.status == "ok";
      if (done) ++resumed;
      // Never run, failed last time, or run again (same result) for its trajectory.
      if (!done) pending[gi].push_back(e);
      else if (needs_trajectory(names[gi], e.id)) pending[gi].push_back(e), ++redraws;
    }
  for (const auto& p : pending) to_run += p.size();

  std::cerr << "bench " << cfg.name << ": " << graphs.size() << " graphs x " << total << " episodes of "
            << cfg.episodes_dir << " (" << cfg.per_category << " per category, seed " << cfg.seed << ")"
            << (shard.count > 1 ? ", shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) + " (" +
                                      shard.source + ")"
                                : std::string())
            << "; " << to_run << " to run"
            << (redraws ? " (" + std::to_string(redraws) + " again, to draw them)" : std::string())
            << (resumed ? ", " + std::to_string(resumed) + " done before" : std::string())
            << "; results in " << results_path << "\n";

  BenchProgress progress(names, to_run, ::isatty(STDERR_FILENO) == 1, o.quiet);
  for (const auto& [key, r] : latest)
    if (shard.owns(key.second)) progress.add_previous(r);
  int failed_now = 0, drawing_failed = 0;
  EpisodeDrawer drawer(float(cfg.pixels_per_meter), cfg.video_width, cfg.video_height);

  for (std::size_t gi = 0; gi < graphs.size(); ++gi) {
    const std::string& name = names[gi];
    if (!pending[gi].empty()) {
      ExecutorOptions eo;
      eo.threads = cfg.threads;
      eo.pipelines = cfg.pipelines;
      if (o.record) {
        eo.record_path = recording_path(out, name);
        progress.note("bench: recording " + name + " to " + eo.record_path);
      }
      Executor ex(graphs[gi], eo);
      ex.run(pending[gi], [&](const EpisodeResult& r) {
        BenchRecord rec;
        rec.graph = name;
        rec.episode = r.episode.id;
        rec.category = category_of(r.episode.id);
        rec.seed = r.episode.seed;
        rec.status = r.status;
        rec.error = r.error;
        rec.end_reason = r.end_reason;
        rec.ticks = r.ticks;
        rec.numbers = r.numbers;
        rec.texts = r.texts;
        rec.wall_seconds = r.wall_seconds;
        if (rec.status == "ok" && (!rec.numbers.count("success") || !rec.numbers.count("spl"))) {
          rec.status = "failed";  // unscored: it must not pass for a finished episode
          rec.error = "the judge reported no success/spl: the episode ended (" + rec.end_reason + ", tick " +
                      std::to_string(rec.ticks) + ") before the simulator finished it" +
                      (rec.end_reason == "max_ticks" ? "; raise the graph's max_ticks above the simulator's max_actions"
                                                     : std::string());
        }
        // The trajectory goes to its own file, before the result line that marks the episode done.
        if (const auto t = rec.texts.find("trajectory"); t != rec.texts.end()) {
          write_atomically(episode_files(out, name, rec.episode, rec.category).trajectory, t->second);
          rec.texts.erase(t);
        }
        const auto before = latest.find({name, rec.episode});
        if (before != latest.end() && before->second.status == "ok") {
          progress.add(rec, false);  // re-run only for its trajectory: its result is on disk already
          return;
        }
        appender.append(rec);
        latest[{name, rec.episode}] = rec;
        progress.add(rec, true);
        if (rec.status != "ok") {
          ++failed_now;
          progress.note("bench: FAILED " + name + " episode " + std::to_string(rec.episode) + " (" + rec.category +
                        "): " + rec.error);
        }
      });
      if (!ex.aborted().empty()) throw std::runtime_error("run of " + name + " aborted: " + ex.aborted());
    }
    // Maps and videos of this shard's first episodes, unless drawn before.
    for (std::uint64_t e = 0; e < std::uint64_t(std::min(draw_below, total)); ++e) {
      if (!shard.owns(e)) continue;
      const auto& ep = (*episodes)[std::size_t(e)];
      const EpisodeFiles f = episode_files(out, name, e, category_of(e));
      const fs::path &traj = f.trajectory, &png = f.map, &mp4 = f.video;
      // The goal image, once for all graphs: it needs no trajectory.
      const fs::path goal_png = fs::path(out) / "goals" / ("episode-" + std::to_string(e) + "-" + category_of(e) + ".png");
      if (int(e) < cfg.map_episodes && !fs::exists(goal_png)) {
        try {
          fs::create_directories(goal_png.parent_path());
          const fs::path tmp = goal_png.parent_path() / (goal_png.stem().string() + ".tmp.png");
          drawer.goal(ep, tmp.string());
          fs::rename(tmp, goal_png);
        } catch (const std::exception& ex) {
          ++drawing_failed;
          progress.note("bench: no goal image of episode " + std::to_string(e) + ": " + ex.what());
        }
      }
      const bool want_map = int(e) < cfg.map_episodes && !fs::exists(png);
      const bool want_video = int(e) < cfg.video_episodes && !fs::exists(mp4);
      if (!want_map && !want_video) continue;
      try {
        if (!fs::exists(traj)) throw std::runtime_error("no trajectory (did the episode fail?)");
        std::ifstream in(traj);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const auto poses = parse_trajectory(text);
        if (want_map) {
          fs::create_directories(png.parent_path());
          drawer.map(ep, poses, png.string(), sim_grid_config(graphs[gi]));
        }
        if (want_video) {
          fs::create_directories(mp4.parent_path());
          const fs::path tmp = mp4.parent_path() / (mp4.stem().string() + ".tmp.mp4");
          drawer.video(ep, poses, tmp.string(), sim_grid_config(graphs[gi]));
          fs::rename(tmp, mp4);
        }
      } catch (const std::exception& ex) {
        ++drawing_failed;
        progress.note("bench: no map/video of " + name + " episode " + std::to_string(e) + ": " + ex.what());
      }
    }
  }
  progress.finish();

  std::vector<BenchRecord> mine;
  for (const auto& [key, r] : latest)
    if (shard.owns(key.second) && key.second < std::uint64_t(total)) mine.push_back(r);
  std::vector<std::string> house_of;
  for (const auto& ep : *episodes) house_of.push_back(ep.scene_id);
  const ReportSummary s = write_report(manifest, mine, house_of, out);
  std::cerr << "bench: " << counted(std::size_t(s.scored), "episode") << " scored, " << s.failed << " failed; table in " << out
            << "/table.{md,csv,json}" << (s.chart_problem.empty() ? ", chart " + out + "/chart.png" : std::string())
            << "\n";
  if (!s.chart_problem.empty()) std::cerr << "bench: no chart: " << s.chart_problem << "\n";
  if (s.failed > 0)
    std::cerr << "bench: " << counted(std::size_t(s.failed), "episode") << " failed (their lines in " << results_path
              << " say why); run the same command again to retry them\n";
  return {s.failed > 0 || drawing_failed > 0 || !s.chart_problem.empty() ? 1 : 0, out};
}


}  // namespace fn::eval
