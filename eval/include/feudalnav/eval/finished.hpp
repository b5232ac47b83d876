// What a benchmark has finished so far, read from its output directories (one
// run's, or the shards' of one benchmark), while it may still be running:
// `feudalnav results` makes the same table and statistics from it as bench
// does at the end, with no second implementation of the arithmetic.
#pragma once

#include <string>
#include <vector>

#include "feudalnav/eval/manifest.hpp"
#include "feudalnav/eval/results.hpp"

namespace fn::eval {

struct Finished {
  BenchManifest manifest;            ///< the benchmark's (the first directory's; the others share its identity)
  std::vector<BenchRecord> records;  ///< the latest record of each (graph, episode) of every directory
  int directories = 0;               ///< how many were read
  int expected = 0;                  ///< (graph, episode) pairs the directories' shards hold in all
};

/// Reads `dirs` (each with bench.json and results.jsonl). Directories of different benchmarks
/// are read together when they ran the same episodes with the same seed (they differ in their
/// graphs only), so that a probe config's graphs pair with a table's episode by episode.
/// Throws UsageError for a directory that is no bench output, std::runtime_error for
/// benchmarks of other episodes or seeds, a graph name meaning two graphs, or two copies of
/// one shard.
Finished read_finished(const std::vector<std::string>& dirs);

/// Forward moves as a share of the actions, in %: the path walked over the forward step
/// (sim::AgentConfig), over the actions taken, pooled over `records`.
double forward_share(const std::vector<BenchRecord>& records);

}  // namespace fn::eval
