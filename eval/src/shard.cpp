#include "feudalnav/eval/shard.hpp"

#include <cstdlib>

#include "feudalnav/framework/usage_error.hpp"

namespace fn::eval {
namespace {

int parse_int(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < 0 || v > 1000000)
    throw UsageError(what + " expects a non-negative integer, got '" + text + "'");
  return int(v);
}

Shard checked(Shard s) {
  if (s.count < 1) throw UsageError(s.source + ": the shard count must be at least 1");
  if (s.index >= s.count)
    throw UsageError(s.source + ": shard " + std::to_string(s.index) + " is not below the count " + std::to_string(s.count) +
                     " (shards are numbered from 0)");
  return s;
}

}  // namespace

Shard resolve_shard(const std::string& flag, int count, const std::function<const char*(const char*)>& getenv) {
  Shard s;
  if (!flag.empty()) {
    const auto slash = flag.find('/');
    if (slash == std::string::npos) throw UsageError("--shard expects I/N (e.g. 0/4), got '" + flag + "'");
    s.index = parse_int(flag.substr(0, slash), "--shard");
    s.count = parse_int(flag.substr(slash + 1), "--shard");
    s.source = "--shard " + flag;
    return checked(s);
  }
  if (const char* id = getenv("SLURM_ARRAY_TASK_ID")) {
    const char* min = getenv("SLURM_ARRAY_TASK_MIN");
    const char* n = getenv("SLURM_ARRAY_TASK_COUNT");
    s.index = parse_int(id, "SLURM_ARRAY_TASK_ID") - (min ? parse_int(min, "SLURM_ARRAY_TASK_MIN") : 0);
    if (count > 0) s.count = count;
    else if (n) s.count = parse_int(n, "SLURM_ARRAY_TASK_COUNT");
    else throw UsageError("SLURM_ARRAY_TASK_ID is set but not SLURM_ARRAY_TASK_COUNT: give --shard-count");
    s.source = "SLURM_ARRAY_TASK_ID " + std::string(id);
    if (s.index < 0) throw UsageError(s.source + " is below SLURM_ARRAY_TASK_MIN");
    return checked(s);
  }
  if (const char* id = getenv("JOB_COMPLETION_INDEX")) {
    s.index = parse_int(id, "JOB_COMPLETION_INDEX");
    if (count > 0) s.count = count;
    else if (const char* n = getenv("FEUDALNAV_SHARD_COUNT")) s.count = parse_int(n, "FEUDALNAV_SHARD_COUNT");
    else throw UsageError("JOB_COMPLETION_INDEX is set: give the Job's completions as --shard-count or FEUDALNAV_SHARD_COUNT");
    s.source = "JOB_COMPLETION_INDEX " + std::string(id);
    return checked(s);
  }
  if (count > 0) throw UsageError("--shard-count needs --shard, SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX");
  return s;
}

}  // namespace fn::eval
