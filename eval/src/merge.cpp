#include "feudalnav/eval/merge.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>

#include "feudalnav/framework/usage_error.hpp"
#include "feudalnav/eval/episodes.hpp"
#include "feudalnav/eval/manifest.hpp"
#include "feudalnav/eval/report.hpp"
#include "feudalnav/eval/results.hpp"

namespace fn::eval {
namespace fs = std::filesystem;


int merge_shards(const std::vector<std::string>& dirs, const std::string& out_arg, const std::vector<std::string>& compare,
                 bool allow_mixed_builds) {
  std::vector<BenchManifest> manifests(dirs.size());
  for (std::size_t i = 0; i < dirs.size(); ++i)
    if (!read_manifest(dirs[i], manifests[i]))
      throw UsageError(dirs[i] + " is not a bench output directory (it has no bench.json)");
  const BenchManifest& first = manifests.front();
  const int count = first.shard.count;
  std::map<int, std::string> by_index;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const std::string diff = identity_difference(first, manifests[i]);
    if (!diff.empty())
      throw std::runtime_error(dirs[i] + " is another benchmark than " + dirs[0] + " (differs in: " + diff + ")");
    if (manifests[i].shard.count != count)
      throw std::runtime_error(dirs[i] + " is a shard of " + std::to_string(manifests[i].shard.count) + ", " + dirs[0] +
                               " of " + std::to_string(count));
    const int index = manifests[i].shard.index;
    if (by_index.count(index))
      throw std::runtime_error(dirs[i] + " and " + by_index[index] + " are both shard " + std::to_string(index));
    by_index[index] = dirs[i];
  }
  // Shards written by different builds: their results may come from different code. A rebuilt
  // binary of the same code has the same hash; anything else is refused unless allowed.
  std::map<std::string, std::vector<std::string>> dirs_of_build;
  std::vector<std::string> unrecorded;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    if (manifests[i].builds.empty()) unrecorded.push_back(dirs[i]);
    for (const std::string& b : manifests[i].builds) dirs_of_build[b].push_back(dirs[i]);
  }
  if (dirs_of_build.size() > 1) {
    std::string which;
    for (const auto& [build, ds] : dirs_of_build) {
      which += (which.empty() ? "" : "; ") + build + ":";
      for (const auto& d : ds) which += " " + d;
    }
    if (!allow_mixed_builds)
      throw std::runtime_error("the shards were written by " + std::to_string(dirs_of_build.size()) +
                               " different feudalnav builds (" + which +
                               "): their results may come from different code; re-run the odd shards with one "
                               "build, or merge with --allow-mixed-builds if the code did not change what they run");
    std::cerr << "bench: merging shards of " << dirs_of_build.size() << " feudalnav builds (" << which << ")\n";
  }
  if (!unrecorded.empty() && !dirs_of_build.empty())
    std::cerr << "bench: " << counted(unrecorded.size(), "shard") << " (" << unrecorded.front()
              << (unrecorded.size() > 1 ? ", ..." : "") << ") recorded no build (an older feudalnav wrote them)\n";

  std::string missing;
  for (int i = 0; i < count; ++i)
    if (!by_index.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  if (!missing.empty())
    throw std::runtime_error("shard(s) " + missing + " of " + std::to_string(count) + " are missing from the merge");

  std::string out = out_arg;
  if (out.empty()) {
    const fs::path parent = fs::path(dirs[0]).lexically_normal().parent_path();
    for (const auto& d : dirs)
      if (fs::path(d).lexically_normal().parent_path() != parent)
        throw UsageError("the shard directories have no common parent: give --out");
    out = parent.empty() ? "." : parent.string();
  }
  for (const auto& d : dirs)
    if (fs::exists(out) && fs::equivalent(fs::path(out), fs::path(d)))
      throw UsageError("--out " + out + " is one of the shards; merge into another directory");

  BenchManifest existing;
  if (read_manifest(out, existing) && !identity_difference(existing, first).empty())
    throw std::runtime_error(out + " holds results of another benchmark (differs in: " +
                             identity_difference(existing, first) + "); merge into another --out");

  // Every (graph, episode) of a shard must be there: a merge of unfinished shards is no table.
  const int total = 6 * first.per_category();
  std::vector<BenchRecord> all;
  for (int i = 0; i < count; ++i) {
    const std::string& dir = by_index[i];
    const auto latest = latest_records(read_results(dir + "/results.jsonl", false));
    int absent = 0;
    for (const auto& [name, file] : first.graphs())
      for (int e = i; e < total; e += count) {
        const auto it = latest.find({name, std::uint64_t(e)});
        if (it == latest.end()) ++absent;
        else all.push_back(it->second);
      }
    if (absent > 0)
      throw std::runtime_error(dir + " is unfinished: " + std::to_string(absent) +
                               " episodes have no result (run its command again to finish it)");
  }

  fs::create_directories(out);
  {
    ResultsAppender fresh((fs::remove(out + "/results.jsonl"), out + "/results.jsonl"));
    for (const auto& r : all) fresh.append(r);
  }
  BenchManifest merged = first;
  merged.shard = Shard{0, 1, "merge"};
  merged.builds.clear();
  for (const auto& [build, ds] : dirs_of_build) merged.builds.push_back(build);
  if (!first.has_report)  // written before the ground-truth marks: read them off the graph files
    for (const auto& [name, file] : first.graphs()) {
      try {
        if (!ground_truth_readers(load_graph_file(file)).empty()) merged.ground_truth_graphs.push_back(name);
      } catch (const std::exception& e) {
        std::cerr << "bench: cannot tell whether graph " << name << " reads ground truth (" << e.what() << ")\n";
      }
    }
  std::vector<BenchGraph> named;
  for (const auto& [name, file] : first.graphs()) named.push_back(BenchGraph{}), named.back().name = name;
  for (const auto& pair : parse_compare(compare, named, merged.seed_groups))
    if (std::find(merged.compare.begin(), merged.compare.end(), pair) == merged.compare.end()) merged.compare.push_back(pair);
  write_manifest(out, merged);
  for (const auto& d : dirs)
    for (const char* sub : {"maps", "videos", "trajectories"})
      if (fs::is_directory(fs::path(d) / sub))
        fs::copy(fs::path(d) / sub, fs::path(out) / sub,
                 fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const ReportSummary s = write_report(merged, all, episode_houses(first), out);
  std::cerr << "bench: merged " << counted(std::size_t(count), "shard") << ": " << counted(std::size_t(s.scored), "episode") << " scored, " << s.failed
            << " failed; table in " << out << "/table.{md,csv,json}\n";
  if (!s.chart_problem.empty()) std::cerr << "bench: no chart: " << s.chart_problem << "\n";
  return s.failed > 0 || !s.chart_problem.empty() ? 1 : 0;
}

}  // namespace fn::eval
