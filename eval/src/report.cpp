#include "feudalnav/eval/report.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include "feudalnav/eval/chart.hpp"
#include "feudalnav/eval/episodes.hpp"
#include "feudalnav/eval/table.hpp"
#include "feudalnav/framework/resources.hpp"

namespace fn::eval {

BenchTable make_table(const BenchManifest& manifest, const std::vector<BenchRecord>& records,
                      const std::vector<std::string>& house_of) {
  BenchTable table;
  table.name = manifest.name();
  table.per_category = manifest.per_category();
  if (manifest.shard.count > 1)
    table.scope = "shard " + std::to_string(manifest.shard.index) + " of " + std::to_string(manifest.shard.count) +
                  ": one episode in " + std::to_string(manifest.shard.count);
  table.seed = manifest.seed();
  table.bootstrap_resamples = manifest.bootstrap_resamples();
  table.bootstrap_seed = manifest.bootstrap_seed();
  fill_table(table, manifest.graphs(), records);
  for (auto& row : table.rows)
    row.reads_ground_truth = std::find(manifest.ground_truth_graphs.begin(), manifest.ground_truth_graphs.end(),
                                       row.graph) != manifest.ground_truth_graphs.end();
  std::vector<std::string> names;
  for (const auto& [name, file] : manifest.graphs()) names.push_back(name);
  table.statistics = table_statistics(names, records, house_of, manifest.compare, table.bootstrap_resamples,
                                      table.bootstrap_seed, manifest.seed_groups);
  return table;
}

std::vector<std::string> episode_houses(const BenchManifest& m) {
  const std::string dir = m.identity.value("episodes", std::string());
  if (dir.empty() || !has_episode_files(dir)) {
    std::cerr << "bench: the episode set " << dir << " is not here: the table has no bootstrap over houses\n";
    return {};
  }
  Resources resources;
  const auto episodes = load_episode_set(resources, dir, m.per_category());
  if (episode_set_digest(*episodes, m.per_category()) != m.identity.value("episodes_digest", std::string())) {
    std::cerr << "bench: " << dir << " is another episode set than the results were run on: no bootstrap over houses\n";
    return {};
  }
  std::vector<std::string> out;
  for (const auto& e : *episodes) out.push_back(e.scene_id);
  return out;
}

ReportSummary write_report(const BenchManifest& manifest, const std::vector<BenchRecord>& records,
                           const std::vector<std::string>& house_of, const std::string& out_dir) {
  const BenchTable table = make_table(manifest, records, house_of);
  write_table_markdown(table, out_dir + "/table.md");
  write_table_csv(table, out_dir + "/table.csv");
  write_table_json(table, out_dir + "/table.json");
  ReportSummary s;
  for (const auto& row : table.rows) {
    s.scored += row.cells.back().episodes;
    s.failed += row.cells.back().failed;
  }
  s.chart_problem = write_chart(table, out_dir + "/chart.gp", out_dir + "/chart.png");
  std::cout << terminal_summary(table) << "every category, with intervals: " << out_dir << "/table.md\n";
  return s;
}

}  // namespace fn::eval
