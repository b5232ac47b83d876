// `feudalnav cluster DATA`: the training clusters (learning/src/
// clusters.cpp) of every trajectory under DATA, in parallel, cached as
// <traj>/clusters.json, with statistics per house: clusters per visited room,
// frames per cluster, and purity (share of a cluster's frames in the room of
// its centre; rooms come from the house, for the statistics only).
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/scene_io.hpp"
#include "feudalnav/learning/clusters.hpp"
#include "feudalnav/framework/progress.hpp"

namespace fn::tools {
namespace {

struct HouseStats {
  int trajectories = 0, frames = 0, clusters = 0, rooms_visited = 0, pure_frames = 0;
};

int room_at(const std::vector<sim::Room>& rooms, float x, float z) {
  for (std::size_t i = 0; i < rooms.size(); ++i)
    if (x >= rooms[i].min_xz.x() && x <= rooms[i].max_xz.x() && z >= rooms[i].min_xz.y() && z <= rooms[i].max_xz.y()) return int(i);
  return -1;
}

int run_cluster(const std::vector<std::string>& argv) {
  learning::ClusterConfig c;
  std::string data, report;
  int threads = 0;  // 0 = cores
  auto app = cli::make_app("cluster",
                           "Builds the keypoint-matching clusters of every trajectory under DATA (LAVN layout):\n"
                           "each frame joins the cluster centre it matches best when the confidence exceeds psi,\n"
                           "else founds a new one. Cached per trajectory as clusters.json; prints statistics per house.");
  app->add_option("data", data, "dataset root (as written by collect)")->required();
  cli::number(*app, "--psi", c.psi, "join threshold on the matcher's confidence")->capture_default_str();
  app->add_option("--detector", c.detector, "orb, akaze or sift")->capture_default_str();
  cli::threads(*app, threads);
  int limit = 0;
  cli::integer(*app, "--trajectories", limit, "cluster only the first N trajectories (0 = all)");
  app->add_option("--report", report, "also write the statistics as Markdown to this file");
  return cli::run("cluster", *app, argv, [&] {
    auto dirs = learning::find_trajectories(data);
    if (limit > 0 && std::size_t(limit) < dirs.size()) dirs.resize(std::size_t(limit));
    if (dirs.empty()) throw std::runtime_error(data + ": no trajectories (no traj_*/worker_graph.json)");
    std::vector<learning::LavnTrajectory> trajs;
    long total = 0;
    for (const auto& d : dirs) trajs.push_back(learning::read_trajectory(d)), total += long(trajs.back().frames.size());
    Progress progress("cluster", total, "frames");
    std::atomic<std::size_t> next{0};
    std::mutex mutex;
    std::map<std::string, HouseStats> houses;
    std::vector<int> sizes;
    // The error of the lowest-numbered failing trajectory that ran, so that one thread's report does not
    // depend on timing; the other threads stop at their next trajectory.
    std::size_t error_at = trajs.size();
    std::string error;
    auto work = [&] {
      for (std::size_t i; (i = next++) < trajs.size();) try {
        {
          std::lock_guard<std::mutex> lock(mutex);
          if (!error.empty()) return;
        }
        const auto& t = trajs[i];
        int reported = 0;
        const auto cl = learning::trajectory_clusters(t, c, [&](int done, int) {
          progress.advance(done - reported);
          reported = done;
        });
        const auto scene = sim::load_scene(sim::scene_spec_for(t.env_name));
        std::set<int> rooms;
        int pure = 0;
        std::vector<int> size(cl.centre_frame.size(), 0);
        for (std::size_t f = 0; f < t.frames.size(); ++f) {
          const auto& p = t.frames[f].location;
          const int r = room_at(scene->rooms, p.x(), p.z());
          rooms.insert(r);
          const auto& cp = t.frames[std::size_t(cl.centre_frame[std::size_t(cl.cluster_of_frame[f])])].location;
          pure += r == room_at(scene->rooms, cp.x(), cp.z());
          ++size[std::size_t(cl.cluster_of_frame[f])];
        }
        rooms.erase(-1);
        std::lock_guard<std::mutex> lock(mutex);
        HouseStats& h = houses[t.env_name];
        ++h.trajectories;
        h.frames += int(t.frames.size());
        h.clusters += int(cl.centre_frame.size());
        h.rooms_visited += int(rooms.size());
        h.pure_frames += pure;
        sizes.insert(sizes.end(), size.begin(), size.end());
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (i < error_at) error_at = i, error = e.what();
      }
    };
    const int workers = cli::thread_count(threads);
    std::vector<std::thread> pool;
    for (int i = 0; i < workers; ++i) pool.emplace_back(work);
    for (auto& t : pool) t.join();
    if (!error.empty()) throw std::runtime_error(error);
    progress.finish();
    HouseStats all;
    std::string table = "| house | trajectories | frames | clusters | clusters per visited room | frames per cluster | purity |\n"
                        "|---|---|---|---|---|---|---|\n";
    char line[256];
    for (const auto& [house, h] : houses) {
      std::snprintf(line, sizeof line, "| %s | %d | %d | %d | %.1f | %.1f | %.0f %% |\n", house.c_str(), h.trajectories, h.frames,
                    h.clusters, double(h.clusters) / std::max(1, h.rooms_visited), double(h.frames) / std::max(1, h.clusters),
                    100.0 * h.pure_frames / std::max(1, h.frames));
      table += line;
      all.trajectories += h.trajectories, all.frames += h.frames, all.clusters += h.clusters;
      all.rooms_visited += h.rooms_visited, all.pure_frames += h.pure_frames;
    }
    std::sort(sizes.begin(), sizes.end());
    std::snprintf(line, sizeof line,
                  "| **all %zu houses** | %d | %d | %d | %.1f | %.1f (median %d, max %d) | %.0f %% |\n", houses.size(),
                  all.trajectories, all.frames, all.clusters, double(all.clusters) / std::max(1, all.rooms_visited),
                  double(all.frames) / std::max(1, all.clusters), sizes.empty() ? 0 : sizes[sizes.size() / 2],
                  sizes.empty() ? 0 : sizes.back(), 100.0 * all.pure_frames / std::max(1, all.frames));
    const std::string summary = std::string("psi ") + std::to_string(c.psi).substr(0, 4) + ", " + c.detector + "\n\n" +
                                "| house | trajectories | frames | clusters | clusters per visited room | frames per cluster | purity |\n"
                                "|---|---|---|---|---|---|---|\n" + line;
    std::printf("%s", summary.c_str());
    if (!report.empty()) {
      std::ofstream out(report);
      if (!out) throw std::runtime_error("cannot write " + report);
      out << summary << "\nPer house:\n\n" << table;
      std::printf("wrote %s\n", report.c_str());
    }
    return 0;
  });
}

}  // namespace
FEUDALNAV_COMMAND("cluster", "keypoint-matching training clusters of demonstrations (psi), with statistics", run_cluster);
}  // namespace fn::tools
