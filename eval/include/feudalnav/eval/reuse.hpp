// `bench --reuse DIR`: the finished episodes of an earlier benchmark that a
// larger or wider one would run again to the same result, taken from its
// output directory instead (docs/BENCH.md, "Growing a run, or adding a graph").
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "feudalnav/eval/manifest.hpp"
#include "feudalnav/eval/results.hpp"
#include "feudalnav/framework/graph.hpp"
#include "feudalnav/sim/episodes.hpp"

namespace fn::eval {

/// OUT/trajectories/GRAPH/episode-I-CATEGORY.txt: where bench saves the poses of an episode it draws.
std::filesystem::path trajectory_path(const std::filesystem::path& out, const std::string& graph, std::uint64_t episode,
                                      const std::string& category);

/// What may be taken from one earlier output directory.
struct ReusePlan {
  std::vector<BenchRecord> records;  ///< finished ("ok") lines, each of a (graph, episode) this run would run
  /// Saved trajectories of those episodes (from, to), so that maps and videos are drawn without a re-run.
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> trajectories;
  std::vector<std::string> graphs;     ///< the graphs whose results are taken
  std::vector<std::string> not_taken;  ///< "NAME (why)" for the graphs of both runs whose results are not
  int episodes = 0;                    ///< indices below this are the same episodes in both runs
};

/// The results of `dir` that the run described by `manifest` (whose graphs, as loaded, are
/// `graphs`; whose episode list is `episodes`; whose episodes' seeds are `seeds`) would produce
/// itself, so that they may be appended to its results instead of being run:
///  - the same seed, and the earlier run's episodes are this run's first ones: its episode-set
///    digest equals that of the first 6 x its per_category episodes here, so that episode i is the
///    same episode, with the same seed, in both;
///  - a graph of the same name with the same files (its own and those it extends), the same
///    overrides, and the same content of every file its parameters name (weights);
///  - episodes `owns` accepts (this run's shard), with their trajectories where saved.
/// Throws std::runtime_error naming `dir` when it holds no bench output or ran another seed.
ReusePlan plan_reuse(const std::string& dir, const BenchManifest& manifest, const std::vector<GraphSpec>& graphs,
                     const std::vector<sim::Episode>& episodes, const std::vector<std::uint64_t>& seeds,
                     const std::function<bool(std::uint64_t)>& owns, const std::filesystem::path& out);

}  // namespace fn::eval
