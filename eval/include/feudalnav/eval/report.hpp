// The outputs of a benchmark from its records: OUT/table.{md,csv,json}, the
// chart (OUT/chart.png, by gnuplot from OUT/chart.gp), and the table on
// stdout. Shared by a run and by `bench --merge`, so that both write the same.
#pragma once

#include <string>
#include <vector>

#include "feudalnav/eval/manifest.hpp"
#include "feudalnav/eval/results.hpp"
#include "feudalnav/eval/table.hpp"

namespace fn::eval {

struct ReportSummary {
  int scored = 0, failed = 0;
  std::string chart_problem;  ///< why there is no chart ("" = drawn)
};

/// The table of `records` (the latest record of each (graph, episode)): every cell with its
/// interval, ground-truth marks, the house bootstrap and the manifest's comparisons.
BenchTable make_table(const BenchManifest& manifest, const std::vector<BenchRecord>& records,
                      const std::vector<std::string>& house_of);

/// Each episode's house, when the benchmark's episode set is on disk and is the one the
/// manifest names (same digest); else empty, with a line on stderr saying why (no bootstrap
/// over houses).
std::vector<std::string> episode_houses(const BenchManifest& manifest);

/// `records`: the latest record of each (graph, episode) to score.
/// `house_of[e]`: episode e's house (scene), for the bootstrap over houses;
/// empty when the episode set is not at hand.
ReportSummary write_report(const BenchManifest& manifest, const std::vector<BenchRecord>& records,
                           const std::vector<std::string>& house_of, const std::string& out_dir);

}  // namespace fn::eval
