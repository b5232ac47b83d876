// `feudalnav results DIR...`: the table of what a benchmark has finished so far,
// from its output directories (a run's, or its shards'), with bench's own
// arithmetic (eval/): success and SPL with their intervals, the house
// bootstrap, paired comparisons with exact McNemar and Holm, how much each
// graph walks, and how its failures ended. Bench writes its table only once every episode is done; this
// reads a run while it goes, or any subset of its shards.
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "cli/cli.hpp"
#include "cli/command.hpp"
#include "feudalnav/eval/config.hpp"
#include "feudalnav/eval/finished.hpp"
#include "feudalnav/eval/report.hpp"
#include "feudalnav/eval/table.hpp"
#include "feudalnav/framework/usage_error.hpp"

namespace fn::tools {
namespace {

using namespace fn::eval;

/// Forward moves as a share of the actions per graph, in all and in failed episodes.
std::string walking_table(const BenchManifest& m, const std::vector<BenchRecord>& records) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(1);
  o << "| graph | forward moves, % of actions | in failed episodes |\n|---|---|---|\n";
  for (const auto& [name, file] : m.graphs()) {
    std::vector<BenchRecord> all, failed;
    for (const auto& r : records)
      if (r.graph == name && r.status == "ok") {
        all.push_back(r);
        const auto s = r.numbers.find("success");
        if (s != r.numbers.end() && s->second == 0) failed.push_back(r);
      }
    if (all.empty()) continue;
    o << "| " << name << " | " << forward_share(all) << " | ";
    if (failed.empty()) o << "none failed";
    else o << forward_share(failed);
    o << " |\n";
  }
  return o.str();
}

/// How each graph's failed episodes ended: never stopped, or stopped away from the goal, and how
/// many came within the success distance of it on the way: closest_to_goal against the record's
/// success_distance, both of which the judge reports (1 m, the judge's default, for records from
/// before it reported the distance); results written before closest_to_goal have none, and their
/// column says so.
std::string failure_table(const BenchManifest& m, const std::vector<BenchRecord>& records) {
  std::ostringstream o;
  o << "| graph | failed episodes | never stopped | stopped away | came within the success distance and did not stop there |\n"
       "|---|---|---|---|---|\n";
  const auto share = [](int k, int n) {
    std::ostringstream s;
    s << k << " (" << std::fixed << std::setprecision(1) << (n > 0 ? 100.0 * k / n : 0.0) << " %)";
    return s.str();
  };
  const auto metres = [](double d) {
    std::ostringstream s;
    s << d << " m";
    return s.str();
  };
  for (const auto& [name, file] : m.graphs()) {
    int failed = 0, never_stopped = 0, came_near = 0, with_closest = 0;
    std::set<double> distances;  // the success distances of this graph's records with closest_to_goal
    for (const auto& r : records) {
      if (r.graph != name || r.status != "ok") continue;
      const auto s = r.numbers.find("success");
      if (s == r.numbers.end() || s->second != 0) continue;
      ++failed;
      never_stopped += r.end_reason != "stop";
      if (const auto c = r.numbers.find("closest_to_goal"); c != r.numbers.end()) {
        const auto d = r.numbers.find("success_distance");
        const double near = d != r.numbers.end() ? d->second : 1.0;
        distances.insert(near);
        ++with_closest;
        came_near += c->second <= near;
      }
    }
    if (failed == 0) continue;
    o << "| " << name << " | " << failed << " | " << share(never_stopped, failed) << " | "
      << share(failed - never_stopped, failed) << " | ";
    if (with_closest == 0) {
      o << "not recorded";
    } else {
      o << share(came_near, with_closest) << " within ";
      for (auto it = distances.begin(); it != distances.end(); ++it)
        o << (it == distances.begin() ? "" : " or ") << metres(*it);
      if (with_closest < failed) o << ", of those recorded";
    }
    o << " |\n";
  }
  return o.str();
}

int run_results(const std::vector<std::string>& argv) {
  std::vector<std::string> dirs, compare, seed_groups;
  std::string out;
  auto app = cli::make_app(
      "results",
      "The table of what a benchmark has finished so far, from its output directories (a run's, or any of its\n"
      "shards', e.g. results/learned-100/shard-*-of-10): success and SPL per graph with intervals, the house\n"
      "bootstrap, the config's comparisons and --compare's (exact McNemar, Holm), seed groups (--seed-group:\n"
      "the mean over training seeds, their spread, and intervals over houses and seeds), forward moves as a share\n"
      "of each graph's actions, and how its failures ended (never stopped, stopped away, came within the\n"
      "success distance of the goal). The same arithmetic as bench's own table; prints, and writes only with --out.");
  app->add_option("DIR", dirs, "bench output directories of one benchmark")->required();
  app->add_option("--compare", compare, "A,B: also compare graph A with graph B on the episodes both finished; repeatable")
      ->type_name("A,B");
  app->add_option("--seed-group", seed_groups,
                  "NAME=A,B,...: graphs that are one recipe trained with several seeds, reported over their seeds (mean, "
                  "spread, an interval over houses and seeds); NAME may then be used in --compare; repeatable")
      ->type_name("NAME=A,B,...");
  cli::out(*app, out, "also write table.{md,csv,json} and chart.png of what is finished into this directory");
  return cli::run("results", *app, argv, [&] {
    Finished f = read_finished(dirs);
    BenchManifest m = f.manifest;
    m.shard = Shard{0, 1, "results"};
    std::vector<BenchGraph> named;
    for (const auto& [name, file] : m.graphs()) named.push_back(BenchGraph{}), named.back().name = name;
    for (const auto& g : parse_seed_groups(seed_groups, named)) {
      if (std::any_of(m.seed_groups.begin(), m.seed_groups.end(), [&](const SeedGroup& h) { return h.name == g.name; }))
        throw UsageError("--seed-group " + g.name + ": the benchmark already has a seed group of that name");
      m.seed_groups.push_back(g);
    }
    for (const auto& pair : parse_compare(compare, named, m.seed_groups))
      if (std::find(m.compare.begin(), m.compare.end(), pair) == m.compare.end()) m.compare.push_back(pair);
    int finished = 0;
    for (const auto& r : f.records) finished += r.status == "ok";
    std::cout << "results: " << m.name() << ", " << counted(std::size_t(f.directories), "directory", "directories") << ": "
              << finished << " of " << f.expected << " graph episodes finished\n";
    if (finished == 0) return 1;
    const std::vector<std::string> houses = episode_houses(m);
    if (!out.empty()) {
      std::filesystem::create_directories(out);
      const ReportSummary s = write_report(m, f.records, houses, out);
      std::cout << "wrote " << out << "/table.{md,csv,json}" << (s.chart_problem.empty() ? " and chart.png" : "") << "\n";
    } else {
      BenchTable table = make_table(m, f.records, houses);
      if (f.directories > 1 || f.manifest.shard.count > 1)
        table.scope = std::to_string(finished) + " of " + std::to_string(f.expected) + " graph episodes";
      std::cout << terminal_summary(table) << "\n" << statistics_markdown(table);
    }
    std::cout << "\n" << walking_table(m, f.records) << "\n" << failure_table(m, f.records);
    return 0;
  });
}

}  // namespace
FEUDALNAV_COMMAND("results", "the table of a benchmark's finished episodes so far, from its output directories", run_results);
}  // namespace fn::tools
