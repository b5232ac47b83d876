// The benchmark table in the paper's layout: one row per graph; columns
// straight / curved x easy / medium / hard, each path type's average and the
// overall average; success and SPL in %, each with a 95 % interval (Wilson
// for success, a seeded percentile bootstrap for SPL). Written as OUT/table.md,
// table.csv and table.json; the same records give byte-identical files, in
// whatever order the episodes finished.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "feudalnav/eval/results.hpp"
#include "feudalnav/eval/stats.hpp"

namespace fn::eval {

struct TableColumn {
  std::string key;    ///< "straight_easy", ..., "straight" (average), "curved", "all"
  std::string title;  ///< "Straight easy", "Straight avg", ...
};
/// The nine columns in order.
const std::array<TableColumn, 9>& table_columns();

struct TableCell {
  int episodes = 0;  ///< scored (status ok)
  int failed = 0;    ///< failed episodes, not scored
  Interval success, spl;
};

struct TableRow {
  std::string graph, file;
  bool reads_ground_truth = false;  ///< an upper bound (the oracle), not an agent: marked with a dagger
  std::array<TableCell, 9> cells;
};

struct BenchTable {
  std::string name;
  /// What part of the benchmark the table covers: "" for all of it, or e.g.
  /// "shard 0 of 10: one episode in 10" (titles say so).
  std::string scope;
  int per_category = 0;
  std::uint64_t seed = 0;
  int bootstrap_resamples = 2000;
  std::uint64_t bootstrap_seed = 1;
  std::vector<TableRow> rows;
  /// The house bootstrap and the paired comparisons (bench_stats.hpp).
  TableStatistics statistics;
};

/// Wilson score interval (95 %) of `successes` out of `n`, in %.
Interval wilson_interval(int successes, int n);
/// Mean of `values` (in [0, 1]) with a percentile bootstrap interval (95 %),
/// in %: `resamples` means of n values drawn with replacement by a
/// mt19937_64 seeded with `seed`. `values` must be in a fixed order.
Interval bootstrap_interval(const std::vector<double>& values, int resamples, std::uint64_t seed);

/// Fills the rows of `table` (graphs in the given order) from the records.
void fill_table(BenchTable& table, const std::vector<std::pair<std::string, std::string>>& graphs,
                const std::vector<BenchRecord>& records);

/// A compact table for the terminal (under 100 columns): per graph, success
/// on straight, curved and all episodes with its interval, and SPL.
/// table.md keeps every column.
std::string terminal_summary(const BenchTable& table);

/// What a comparison shows: "A better" when the Holm-adjusted McNemar p is
/// below 0.05 and (with houses) the house bootstrap's interval excludes 0,
/// says which test alone holds otherwise, or "no difference shown".
std::string comparison_verdict(const PairedComparison& c, bool houses);
/// What a seed group's comparison shows: "A better" (or "B better") when its
/// Holm-adjusted bootstrap p is below 0.05, else "no difference shown".
std::string seed_group_verdict(const SeedGroupEstimate& e);
/// table.md's sections on the house bootstrap, the training seeds and the paired comparisons.
std::string statistics_markdown(const BenchTable& table);

void write_table_markdown(const BenchTable& table, const std::string& path);
void write_table_csv(const BenchTable& table, const std::string& path);
void write_table_json(const BenchTable& table, const std::string& path);

}  // namespace fn::eval
