// The episode set of a benchmark: made by the config's `make` command when its
// directory is missing (under a lock, so that the shards of one cluster job
// make it once), and read in the simulator's own order (ImageGoalSim's
// interleaving: the first 6n episodes hold n of each category).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "feudalnav/framework/resources.hpp"
#include "feudalnav/sim/episodes.hpp"

namespace fn::eval {

/// True when `dir` holds at least one category file.
bool has_episode_files(const std::string& dir);

/// Runs `make` (a shell command; `feudalnav` in it is this binary) when `dir`
/// has no episode files. Throws naming the directory when there is still none.
void ensure_episode_set(const std::string& dir, const std::string& make);

/// The episode list ImageGoalSim reads from `dir`; throws unless its first
/// 6 * per_category episodes hold per_category of each category.
std::shared_ptr<const std::vector<sim::Episode>> load_episode_set(Resources& resources, const std::string& dir,
                                                                   int per_category);

/// A digest (16 hex digits) of what a benchmark runs of an episode set: the
/// first 6 * per_category episodes' ids, scenes, start and goal poses, shortest
/// lengths and categories. A set made again by another `gen-episodes` gets
/// another digest, so results of the old set are never resumed or merged into
/// the new (bench.json). Floats count bit for bit. Scene contents do not count
/// (only their ids). Changing what this hashes makes every bench.json written
/// before refuse to resume, the committed shards of results/learned-100 included.
std::string episode_set_digest(const std::vector<sim::Episode>& episodes, int per_category);

}  // namespace fn::eval
