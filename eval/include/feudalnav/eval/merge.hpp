// `feudalnav bench --merge DIR...`: joins the output directories of one
// benchmark's shards into one, whose table equals a one-host run's.
#pragma once

#include <string>
#include <vector>

namespace fn::eval {

/// Checks that the shards belong to one benchmark and cover every episode,
/// then writes OUT (default: the shards' common parent directory):
/// results.jsonl, bench.json, the table and chart, and the shards' maps and
/// videos. Returns the exit code (1 when episodes failed).
int merge_shards(const std::vector<std::string>& dirs, const std::string& out, const std::vector<std::string>& compare = {});

}  // namespace fn::eval
