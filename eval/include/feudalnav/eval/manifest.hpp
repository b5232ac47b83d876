// OUT/bench.json: what a benchmark output directory holds results of (config
// name, episode set and its digest, per-category count, seed, the files the graphs name, each graph's file, content hash
// and overrides, interval settings) and which shard. A resumed run must match
// it; `bench --merge` checks that its shards match each other.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "feudalnav/eval/config.hpp"
#include "feudalnav/framework/graph.hpp"
#include "feudalnav/eval/shard.hpp"

namespace fn::eval {

struct BenchManifest {
  nlohmann::ordered_json identity;  ///< everything the results depend on
  Shard shard;
  /// What the table reports that the results do not depend on: the pairs of
  /// graphs it compares ([A, B] names), from the config's `compare`.
  std::vector<std::pair<std::string, std::string>> compare;
  /// The config's `seed_groups`, reported over their seeds.
  std::vector<SeedGroup> seed_groups;
  /// The graphs whose actors read ground truth (the oracle's): marked in the
  /// tables and the chart. `has_report` is false for a bench.json written
  /// before these were recorded.
  std::vector<std::string> ground_truth_graphs;
  bool has_report = true;
  /// The feudalnav builds that wrote the directory's results (content hashes of the binary), in
  /// order; empty for a bench.json written before they were recorded. Not part of the identity:
  /// a rebuilt binary may resume a run (it says so), but `bench --merge` refuses shards written
  /// by different builds unless told they may mix.
  std::vector<std::string> builds;

  std::string name() const { return identity.at("name"); }
  int per_category() const { return identity.at("per_category"); }
  std::uint64_t seed() const { return identity.at("seed"); }
  int bootstrap_resamples() const { return identity.at("bootstrap").at("resamples"); }
  std::uint64_t bootstrap_seed() const { return identity.at("bootstrap").at("seed"); }
  /// (display name, file) of each graph in order.
  std::vector<std::pair<std::string, std::string>> graphs() const;
};

/// A content hash (16 hex digits) of the running feudalnav binary (/proc/self/exe): two builds
/// of the same code by the same compiler give the same one. "unknown" when it cannot be read.
const std::string& this_build();

/// The files `graph`'s parameters name (those that are regular files: model weights, episode
/// sets given as one file), each once, in the order the actors name them.
std::vector<std::string> named_files(const GraphSpec& graph);

/// The manifest of `config`'s run as `shard`, on the episode set whose
/// episode_set_digest is `episodes_digest`. `graphs` are the config's graphs as
/// loaded: every file their parameters name (model weights) is recorded by
/// content hash under "files", so that retrained weights never resume into old results.
BenchManifest make_manifest(const BenchConfig& config, const std::vector<GraphSpec>& graphs, const Shard& shard,
                            const std::string& episodes_digest);
/// The identity fields of `after` that `before` lacks, comma-separated: what a
/// newer feudalnav records that an older one did not ("" when none).
std::string identity_additions(const BenchManifest& before, const BenchManifest& after);
/// Reads DIR/bench.json; returns false when there is none. Throws when unreadable.
bool read_manifest(const std::string& dir, BenchManifest& out);
void write_manifest(const std::string& dir, const BenchManifest& manifest);
/// The identity keys in which `a` and `b` differ ("" = none).
std::string identity_difference(const BenchManifest& a, const BenchManifest& b);

}  // namespace fn::eval
