// Which share of a benchmark this process runs: `--shard i/N`, or the array
// index a cluster scheduler gives its tasks (SLURM job arrays, Kubernetes
// indexed Jobs), so that one command line serves every task.
#pragma once

#include <functional>
#include <string>

namespace fn::eval {

struct Shard {
  int index = 0, count = 1;
  std::string source;  ///< where it came from, for the log ("--shard", "SLURM_ARRAY_TASK_ID", ...)
  /// Episode `e` belongs to this shard.
  bool owns(unsigned long long e) const { return e % unsigned(count) == unsigned(index); }
};

/// From `flag` ("i/N", "" = not given) and `count` (--shard-count, 0 = not
/// given), else SLURM_ARRAY_TASK_ID (minus SLURM_ARRAY_TASK_MIN) with
/// SLURM_ARRAY_TASK_COUNT, else JOB_COMPLETION_INDEX with the count from
/// --shard-count or FEUDALNAV_SHARD_COUNT; else the whole benchmark.
/// `getenv` reads the environment (a parameter for tests). Throws UsageError.
Shard resolve_shard(const std::string& flag, int count, const std::function<const char*(const char*)>& getenv);

}  // namespace fn::eval
