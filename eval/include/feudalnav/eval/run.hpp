// Running a benchmark: what `feudalnav bench CONFIG` and Python's
// feudalnav.bench do (docs/BENCH.md).
#pragma once

#include <string>
#include <vector>

namespace fn::eval {

/// A benchmark run; a negative number (or "") keeps the config's value.
struct BenchRunOptions {
  std::string config;  ///< the benchmark definition (YAML)
  std::string out;     ///< output directory; "" = the config's `out` (a shard adds /shard-I-of-N)
  std::string shard;   ///< "I/N"; "" = SLURM_ARRAY_TASK_ID / JOB_COMPLETION_INDEX with shard_count, or all
  int shard_count = 0;
  int threads = -1, pipelines = -1, per_category = 0, maps = -1, videos = -1;
  std::vector<std::string> compare;  ///< "A,B": pairs compared, added to the config's
  /// Earlier output directories whose finished episodes this run takes instead of running them
  /// (the same episodes, seeds, graphs and weights: eval/reuse.hpp).
  std::vector<std::string> reuse;
  bool quiet = false;   ///< no progress bar or per-episode lines (failures are still reported)
  bool record = false;  ///< each graph's run as MCAP, to OUT/recordings/GRAPH[-N].mcap
};

/// How a run ended.
struct BenchRun {
  int status = 0;   ///< 0, or 1 when an episode, a drawing or the chart failed (the table is written)
  std::string out;  ///< the output directory: results.jsonl, bench.json, table.{md,csv,json}, chart.png
};

/// Runs (or resumes) the benchmark: every graph and episode set is checked
/// before anything runs, each finished episode is appended to
/// OUT/results.jsonl at once, then the table, chart, maps and videos are
/// written. Progress and failures go to stderr. Throws GraphError on a
/// malformed config or graph (every problem, file:line each), runtime_error
/// when OUT holds another benchmark or a run aborts.
BenchRun run_benchmark(const BenchRunOptions& options);

}  // namespace fn::eval
