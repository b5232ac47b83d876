// `feudalnav bench --merge DIR...`: joins the output directories of one
// benchmark's shards into one, whose table equals a one-host run's.
#pragma once

#include <string>
#include <vector>

namespace fn::eval {

/// Checks that the shards belong to one benchmark, cover every episode and were written by one
/// feudalnav build (BenchManifest::builds; `allow_mixed_builds` lets several through, saying
/// which), then writes OUT (default: the shards' common parent directory): results.jsonl,
/// bench.json, the table and chart, and the shards' maps and videos. Returns the exit code
/// (1 when episodes failed).
int merge_shards(const std::vector<std::string>& dirs, const std::string& out, const std::vector<std::string>& compare = {},
                 bool allow_mixed_builds = false);

}  // namespace fn::eval
