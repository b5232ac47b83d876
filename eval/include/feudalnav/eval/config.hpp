// A benchmark definition (configs/*.yaml) for `feudalnav bench`: which graphs
// to compare on which episodes, and what to write. docs/BENCH.md describes the
// format; every error names the file, line and column.
//
//   name: main
//   episodes:
//     dir: data/episodes/test-{n}
//     make: feudalnav gen-episodes --split test --per-category {n} --out {dir}
//     per_category: 14
//   seed: 1
//   threads: 0
//   pipelines: 0
//   out: results/main-{n}
//   graphs:
//     - graphs/baselines/oracle.yaml
//     - {file: graphs/baselines/depth_explorer.yaml, name: explorer, set: {explorer.stop_after: 300}}
//   maps: {episodes: 6, videos: 2, pixels_per_meter: 40, video_width: 320, video_height: 240}
//   intervals: {bootstrap: 2000, seed: 1}
//   seed_groups: {feudalnav_seeds: [feudalnav_seed1, feudalnav_seed2, feudalnav_seed3]}
//   compare: [[feudalnav_seeds, explorer]]
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "feudalnav/framework/diagnostic.hpp"
#include "feudalnav/framework/param.hpp"
#include "feudalnav/eval/stats.hpp"

namespace fn::eval {

struct BenchGraph {
  std::string name;  ///< display name: `name:`, else the graph's own name, else the file's stem
  std::string file;
  std::vector<std::pair<std::string, ParamValue>> set;  ///< "actor.param" -> value
  SourceLocation where;
};

struct BenchConfig {
  std::string file;
  std::string name;
  std::string episodes_dir;   ///< {n} replaced
  std::string episodes_make;  ///< shell command making episodes_dir when missing ("" = none); {n}, {dir} replaced
  int per_category = 14;
  std::uint64_t seed = 1;
  int threads = 0, pipelines = 0;
  std::string out;  ///< {n} replaced
  std::vector<BenchGraph> graphs;
  int map_episodes = 0;    ///< top-down maps of episodes 0 .. map_episodes-1
  int video_episodes = 0;  ///< MP4s of episodes 0 .. video_episodes-1
  double pixels_per_meter = 40;
  int video_width = 320, video_height = 240;
  int bootstrap_resamples = 2000;
  std::uint64_t bootstrap_seed = 1;
  /// Pairs of names [A, B] whose paired comparison the table reports (the
  /// claims "A beats B"): graphs, or seed groups; not part of the results' identity.
  std::vector<std::pair<std::string, std::string>> compare;
  /// Graphs that are one recipe trained with several seeds, reported over their
  /// seeds (stats.hpp, SeedGroup); not part of the results' identity.
  std::vector<SeedGroup> seed_groups;
};

/// Loads and checks a config; throws GraphError naming every problem found.
/// `per_category` > 0 replaces the file's value before {n} is substituted.
BenchConfig load_bench_config(const std::string& path, int per_category = 0);

/// `--compare A,B` values as pairs of names, each a graph or one of `groups`;
/// throws UsageError naming a malformed value or an unknown name.
std::vector<std::pair<std::string, std::string>> parse_compare(const std::vector<std::string>& values,
                                                               const std::vector<BenchGraph>& graphs,
                                                               const std::vector<SeedGroup>& groups = {});

/// `--seed-group NAME=A,B,...` values: at least two distinct graphs of `graphs`
/// each, NAME not a graph's name nor given twice; throws UsageError naming what
/// is wrong.
std::vector<SeedGroup> parse_seed_groups(const std::vector<std::string>& values, const std::vector<BenchGraph>& graphs);

}  // namespace fn::eval
