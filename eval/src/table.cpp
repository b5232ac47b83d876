#include "feudalnav/eval/table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

namespace fn::eval {
namespace {

constexpr double kZ95 = 1.959963984540054;

bool in_column(const std::string& column, const std::string& category) {
  if (column == "all") return true;
  if (column == "straight" || column == "curved") return category.rfind(column + "_", 0) == 0;
  return column == category;
}

std::ofstream open_out(const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path);
  return out;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string fmt_interval(const Interval& i) { return fmt(i.value) + " (" + fmt(i.lo) + "–" + fmt(i.hi) + ")"; }

}  // namespace

const std::array<TableColumn, 9>& table_columns() {
  static const std::array<TableColumn, 9> columns{{{"straight_easy", "Straight easy"},
                                                   {"straight_medium", "Straight medium"},
                                                   {"straight_hard", "Straight hard"},
                                                   {"straight", "Straight avg"},
                                                   {"curved_easy", "Curved easy"},
                                                   {"curved_medium", "Curved medium"},
                                                   {"curved_hard", "Curved hard"},
                                                   {"curved", "Curved avg"},
                                                   {"all", "All"}}};
  return columns;
}

Interval wilson_interval(int successes, int n) {
  if (n <= 0) return {};
  const double p = double(successes) / n, z2 = kZ95 * kZ95;
  const double denom = 1 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denom;
  const double half = kZ95 * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / denom;
  // At 0 or n successes the bound is exactly 0 or 1; rounding must not put it beyond the estimate.
  const double low = successes == 0 ? 0.0 : std::min(p, std::max(0.0, centre - half));
  const double high = successes == n ? 1.0 : std::max(p, std::min(1.0, centre + half));
  return {100 * p, 100 * low, 100 * high};
}

Interval bootstrap_interval(const std::vector<double>& values, int resamples, std::uint64_t seed) {
  const std::size_t n = values.size();
  if (n == 0) return {};
  double sum = 0;
  for (double v : values) sum += v;
  std::mt19937_64 rng(seed);  // its output sequence is fixed by the standard
  std::vector<double> means(std::size_t(std::max(1, resamples)));
  for (auto& m : means) {
    double s = 0;
    // rng() % n: the modulo bias is below n / 2^64, and unlike
    // std::uniform_int_distribution it is the same in every standard library.
    for (std::size_t i = 0; i < n; ++i) s += values[std::size_t(rng() % n)];
    m = s / double(n);
  }
  std::sort(means.begin(), means.end());
  auto rank = [&](double q) { return means[std::size_t(std::lround(q * double(means.size() - 1)))]; };
  return {100 * sum / double(n), 100 * rank(0.025), 100 * rank(0.975)};
}

void fill_table(BenchTable& table, const std::vector<std::pair<std::string, std::string>>& graphs,
                const std::vector<BenchRecord>& records) {
  // Sorted by episode so that the bootstrap sees one order however the run went.
  std::map<std::string, std::map<std::uint64_t, const BenchRecord*>> by_graph;
  for (const auto& r : records) by_graph[r.graph][r.episode] = &r;
  table.rows.clear();
  for (const auto& [name, file] : graphs) {
    TableRow row;
    row.graph = name;
    row.file = file;
    for (std::size_t c = 0; c < table_columns().size(); ++c) {
      const std::string& key = table_columns()[c].key;
      TableCell& cell = row.cells[c];
      std::vector<double> spl;
      int successes = 0;
      for (const auto& [episode, r] : by_graph[name]) {
        if (!in_column(key, r->category)) continue;
        if (r->status != "ok") {
          ++cell.failed;
          continue;
        }
        const auto s = r->numbers.find("success"), p = r->numbers.find("spl");
        if (s == r->numbers.end() || p == r->numbers.end())
          throw std::runtime_error("graph " + name + ", episode " + std::to_string(episode) +
                                   ": no success/spl reported (does the graph have an ImageGoalJudge?)");
        successes += s->second > 0.5 ? 1 : 0;
        spl.push_back(p->second);
      }
      cell.episodes = int(spl.size());
      cell.success = wilson_interval(successes, cell.episodes);
      cell.spl = bootstrap_interval(spl, table.bootstrap_resamples, table.bootstrap_seed);
    }
    table.rows.push_back(std::move(row));
  }
}


void write_table_markdown(const BenchTable& table, const std::string& path) {
  auto out = open_out(path);
  out << "# " << table.name << ": " << table.per_category << " episodes per category, seed " << table.seed
      << (table.scope.empty() ? "" : " (" + table.scope + ")") << "\n\n"
      << "Succ and SPL in %, with 95 % intervals in brackets: Wilson for Succ, percentile bootstrap ("
      << table.bootstrap_resamples << " resamples, seed " << table.bootstrap_seed << ") for SPL.\n\n| Graph |";
  for (const auto& c : table_columns()) out << " " << c.title << " Succ | " << c.title << " SPL |";
  out << " Episodes | Failed |\n|---|";
  for (std::size_t i = 0; i < table_columns().size(); ++i) out << "---|---|";
  out << "---|---|\n";
  bool any_failed = false, any_truth = false;
  for (const auto& row : table.rows) {
    out << "| " << row.graph << (row.reads_ground_truth ? " †" : "") << " |";
    any_truth = any_truth || row.reads_ground_truth;
    for (const auto& cell : row.cells) {
      if (cell.episodes == 0) out << " – | – |";
      else out << " " << fmt_interval(cell.success) << " | " << fmt_interval(cell.spl) << " |";
    }
    const TableCell& all = row.cells.back();
    out << " " << all.episodes << " | " << all.failed << " |\n";
    any_failed = any_failed || all.failed > 0;
  }
  if (any_failed) out << "\n**Some episodes failed** and are not scored; see the `error` of their lines in results.jsonl.\n";
  if (any_truth) out << "\n† reads ground truth (an upper bound, not an agent).\n";
  out << statistics_markdown(table);
}

std::string comparison_verdict(const PairedComparison& c, bool houses) {
  const bool significant = c.p_holm < 0.05;
  const bool house_excludes_zero = houses && (c.difference.lo > 0 || c.difference.hi < 0);
  if (!significant && !house_excludes_zero) return "no difference shown";
  const std::string better = c.difference.value > 0 ? c.a + " better" : c.b + " better";
  if (significant && (house_excludes_zero || !houses)) return better;
  return better + (significant ? " by McNemar (Holm), not by the house bootstrap" : " by the house bootstrap only");
}

std::string seed_group_verdict(const SeedGroupEstimate& e) {
  if (e.p_holm >= 0.05) return "no difference shown";
  return (e.mean.value > 0 ? e.group : e.other) + " better";
}

namespace {

/// How many of the seed groups' estimates are comparisons (the rest are a group's own success).
std::size_t group_comparisons(const TableStatistics& st) {
  return std::size_t(std::count_if(st.seed_groups.begin(), st.seed_groups.end(),
                                   [](const SeedGroupEstimate& e) { return !e.other.empty(); }));
}

/// "45.0, 33.3, 35.0": each seed's figure, signed for differences.
std::string each_seed(const SeedGroupEstimate& e) {
  std::string out;
  char b[32];
  for (double v : e.per_seed) {
    std::snprintf(b, sizeof b, e.other.empty() ? "%.1f" : "%+.1f", v);
    out += (out.empty() ? "" : ", ") + std::string(b);
  }
  return out;
}

/// table.md's section on the seed groups: each group's success over its seeds, then its comparisons.
std::string seed_groups_markdown(const BenchTable& table) {
  const TableStatistics& st = table.statistics;
  if (st.seed_groups.empty()) return "";
  std::ostringstream out;
  const std::string resampled = st.houses ? "houses (each with all its episodes)" : "episodes";
  out << "\n## Training seeds\n\nA seed group is one recipe trained with several seeds. Its success is the mean over "
         "its seeds on the episodes all of them scored; the 95 % interval draws "
      << resampled << " and, independently, the seeds with replacement (" << table.bootstrap_resamples
      << " resamples, seed " << table.bootstrap_seed << "), so it holds the training seed's spread as well as the "
         "episodes'. SD is the sample standard deviation across seeds.\n\n"
      << "| Group | Scope | Episodes | Mean success [95 %] | SD across seeds | Each seed |\n|---|---|---|---|---|---|\n";
  char b[96];
  for (const auto& e : st.seed_groups) {
    if (!e.other.empty()) continue;
    std::snprintf(b, sizeof b, "%.1f [%.1f, %.1f] | %.1f", e.mean.value, e.mean.lo, e.mean.hi, e.sd);
    out << "| " << e.group << " | " << e.scope << " | " << e.episodes << " | " << b << " | " << each_seed(e) << " |\n";
  }
  bool compared = false;
  for (const auto& e : st.seed_groups) compared = compared || !e.other.empty();
  if (!compared) return out.str();
  out << "\nA group against a graph or another group: the difference of their mean successes (points) with the same "
         "bootstrap, its two-sided bootstrap p, and that p with Holm's correction over all "
      << st.comparisons.size() + group_comparisons(st) << " comparisons of this table.\n\n"
      << "| A vs B | Episodes | Difference [95 %] | Each seed of A | Bootstrap p | Holm p | Verdict |\n"
         "|---|---|---|---|---|---|---|\n";
  for (const auto& e : st.seed_groups) {
    if (e.other.empty()) continue;
    std::snprintf(b, sizeof b, "%+.1f [%+.1f, %+.1f]", e.mean.value, e.mean.lo, e.mean.hi);
    char p[64];
    std::snprintf(p, sizeof p, "%.3g | %.3g", e.p, e.p_holm);
    out << "| " << e.group << " vs " << e.other << ", " << e.scope << " | " << e.episodes << " | " << b << " | "
        << each_seed(e) << " | " << p << " | " << seed_group_verdict(e) << " |\n";
  }
  return out.str();
}

}  // namespace

std::string statistics_markdown(const BenchTable& table) {
  const TableStatistics& st = table.statistics;
  std::ostringstream out;
  auto iv = [](const Interval& i) { return fmt(i.value) + " (" + fmt(i.lo) + "–" + fmt(i.hi) + ")"; };
  if (st.houses > 0) {
    out << "\n## Success with a bootstrap over houses\n\nEpisodes cluster in " << st.houses
        << " houses: the intervals below draw houses with replacement, each with all its episodes (cluster bootstrap, "
        << table.bootstrap_resamples << " resamples, seed " << table.bootstrap_seed << ").\n\n"
        << "| Graph | Straight Succ | Curved Succ | All Succ |\n|---|---|---|---|\n";
    for (const auto& h : st.by_house) out << "| " << h.graph << " | " << iv(h.straight) << " | " << iv(h.curved) << " | " << iv(h.all) << " |\n";
  } else {
    out << "\nThe episodes' houses are not known here (the episode set is not on disk), so there is no bootstrap over houses.\n";
  }
  out << seed_groups_markdown(table);
  if (st.comparisons.empty()) return out.str();
  out << "\n## Paired comparisons\n\nOn the episodes both graphs scored: the difference in success (points), the "
         "episodes only one solved, the exact McNemar p (two-sided) and that p with Holm's correction over all "
      << st.comparisons.size() + group_comparisons(st) << " comparisons of this table"
      << (st.houses ? ", and the difference's 95 % interval by the bootstrap over houses" : "") << ".\n\n"
      << "| A vs B | Episodes | Difference" << (st.houses ? " (house bootstrap)" : "")
      << " | Only A / only B | McNemar p | Holm p | Verdict |\n|---|---|---|---|---|---|---|\n";
  char p[64], d[64];
  for (const auto& c : st.comparisons) {
    std::snprintf(p, sizeof p, "%.3g | %.3g", c.p, c.p_holm);
    if (st.houses) std::snprintf(d, sizeof d, "%+.1f [%+.1f, %+.1f]", c.difference.value, c.difference.lo, c.difference.hi);
    else std::snprintf(d, sizeof d, "%+.1f", c.difference.value);
    out << "| " << c.a << " vs " << c.b << ", " << c.scope << " | " << c.episodes << " | " << d << " | " << c.a_only << " / " << c.b_only << " | " << p
        << " | " << comparison_verdict(c, st.houses > 0) << " |\n";
  }
  return out.str();
}

std::string terminal_summary(const BenchTable& table) {
  auto column = [](const std::string& key) {
    for (std::size_t i = 0; i < table_columns().size(); ++i)
      if (table_columns()[i].key == key) return i;
    throw std::logic_error("no table column " + key);
  };
  const std::size_t straight = column("straight"), curved = column("curved"), all = column("all");
  std::size_t name_width = 5;
  for (const auto& row : table.rows) name_width = std::max(name_width, std::min<std::size_t>(row.graph.size(), 22) + 2);
  auto success = [](const TableCell& c) {
    if (c.episodes == 0) return std::string("–");
    char b[48];
    std::snprintf(b, sizeof b, "%5.1f [%2.0f, %2.0f]", c.success.value, c.success.lo, c.success.hi);
    return std::string(b);
  };
  auto pad = [](std::string text, std::size_t width) {
    std::size_t shown = 0;  // characters, not bytes ("–" is three bytes)
    for (unsigned char ch : text) shown += (ch & 0xC0) != 0x80;
    return text + std::string(width > shown ? width - shown : 0, ' ');
  };
  std::ostringstream out;
  out << table.name << ": " << table.per_category << " episodes per category, seed " << table.seed
      << (table.scope.empty() ? "" : " (" + table.scope + ")") << "; success in % [95 % interval], SPL in %\n"
      << pad("graph", name_width) << "  " << pad("straight", 17) << "  " << pad("curved", 17) << "  "
      << pad("all", 17) << "  SPL str / cur / all\n";
  bool any_failed = false;
  for (const auto& row : table.rows) {
    std::string name = (row.graph.size() > 22 ? row.graph.substr(0, 21) + "~" : row.graph) + (row.reads_ground_truth ? " †" : "");
    char spl[64];
    const auto& c = row.cells;
    std::snprintf(spl, sizeof spl, "%5.1f %5.1f %5.1f", c[straight].spl.value, c[curved].spl.value, c[all].spl.value);
    out << pad(name, name_width) << "  " << pad(success(c[straight]), 17) << "  " << pad(success(c[curved]), 17) << "  "
        << pad(success(c[all]), 17) << "  " << (c[all].episodes ? spl : "–");
    if (c[all].failed) out << "  (" << c[all].failed << " failed)";
    out << "\n";
    any_failed = any_failed || c[all].failed > 0;
  }
  if (any_failed) out << "some episodes failed and are not scored: see the `error` of their lines in results.jsonl\n";
  for (const auto& row : table.rows)
    if (row.reads_ground_truth) {
      out << "† reads ground truth (an upper bound, not an agent)\n";
      break;
    }
  const TableStatistics& st = table.statistics;
  const std::size_t claims = st.comparisons.size() + group_comparisons(st);  // Holm's family
  if (!st.seed_groups.empty())
    out << "training seeds (the mean over a group's seeds; intervals over " << (st.houses ? "houses" : "episodes")
        << " and seeds" << (group_comparisons(st) ? "; bootstrap p, Holm over " + std::to_string(claims) : "") << "):\n";
  for (const auto& e : st.seed_groups) {  // each group's success over all episodes, and its comparisons
    if (e.other.empty() && e.scope != "all") continue;
    char line[200];
    if (e.other.empty())
      std::snprintf(line, sizeof line, "  %s (%zu seeds), all: %.1f [%.1f, %.1f], SD %.1f across seeds (%s)\n", e.group.c_str(),
                    e.per_seed.size(), e.mean.value, e.mean.lo, e.mean.hi, e.sd, each_seed(e).c_str());
    else
      std::snprintf(line, sizeof line, "  %s vs %s, %s: %+.1f [%+.1f, %+.1f], Holm p %.3g: %s\n", e.group.c_str(),
                    e.other.c_str(), e.scope.c_str(), e.mean.value, e.mean.lo, e.mean.hi, e.p_holm,
                    seed_group_verdict(e).c_str());
    out << line;
  }
  if (!st.comparisons.empty())
    out << "paired (exact McNemar, Holm over " << claims << (st.houses ? "; house bootstrap" : "") << "):\n";
  for (const auto& c : st.comparisons) {
    char line[160];
    std::snprintf(line, sizeof line, "  %s vs %s, %s: %+.1f", c.a.c_str(), c.b.c_str(), c.scope.c_str(), c.difference.value);
    out << line;
    if (st.houses) {
      std::snprintf(line, sizeof line, " [%+.1f, %+.1f]", c.difference.lo, c.difference.hi);
      out << line;
    }
    std::snprintf(line, sizeof line, ", Holm p %.3g: ", c.p_holm);
    out << line << comparison_verdict(c, st.houses > 0) << "\n";
  }
  return out.str();
}

void write_table_csv(const BenchTable& table, const std::string& path) {
  auto out = open_out(path);
  out << "graph,column,episodes,failed,success,success_lo,success_hi,spl,spl_lo,spl_hi\n";
  char buf[256];
  for (const auto& row : table.rows)
    for (std::size_t c = 0; c < row.cells.size(); ++c) {
      const TableCell& cell = row.cells[c];
      std::snprintf(buf, sizeof buf, "%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f", cell.episodes, cell.failed, cell.success.value,
                    cell.success.lo, cell.success.hi, cell.spl.value, cell.spl.lo, cell.spl.hi);
      out << row.graph << "," << table_columns()[c].key << "," << buf << "\n";
    }
}

void write_table_json(const BenchTable& table, const std::string& path) {
  nlohmann::ordered_json j;
  j["benchmark"] = table.name;
  j["episodes_per_category"] = table.per_category;
  j["seed"] = table.seed;
  j["intervals"] = {{"level", 0.95},
                    {"success", "wilson"},
                    {"spl", "percentile bootstrap"},
                    {"bootstrap_resamples", table.bootstrap_resamples},
                    {"bootstrap_seed", table.bootstrap_seed}};
  j["graphs"] = nlohmann::ordered_json::array();
  for (const auto& row : table.rows) {
    nlohmann::ordered_json g;
    g["name"] = row.graph;
    g["file"] = row.file;
    g["reads_ground_truth"] = row.reads_ground_truth;
    for (std::size_t c = 0; c < row.cells.size(); ++c) {
      const TableCell& cell = row.cells[c];
      g["columns"][table_columns()[c].key] = {{"episodes", cell.episodes},
                                              {"failed", cell.failed},
                                              {"success", cell.success.value},
                                              {"success_ci", {cell.success.lo, cell.success.hi}},
                                              {"spl", cell.spl.value},
                                              {"spl_ci", {cell.spl.lo, cell.spl.hi}}};
    }
    j["graphs"].push_back(g);
  }
  const TableStatistics& st = table.statistics;
  j["houses"] = st.houses;
  j["house_bootstrap"] = nlohmann::ordered_json::array();
  for (const auto& h : st.by_house)
    j["house_bootstrap"].push_back({{"graph", h.graph},
                                    {"straight", {h.straight.value, h.straight.lo, h.straight.hi}},
                                    {"curved", {h.curved.value, h.curved.lo, h.curved.hi}},
                                    {"all", {h.all.value, h.all.lo, h.all.hi}}});
  j["comparisons"] = nlohmann::ordered_json::array();
  for (const auto& c : st.comparisons)
    j["comparisons"].push_back({{"a", c.a}, {"b", c.b}, {"scope", c.scope}, {"episodes", c.episodes},
                                {"a_only", c.a_only}, {"b_only", c.b_only}, {"difference", c.difference.value},
                                {"difference_house_ci", st.houses ? nlohmann::ordered_json{c.difference.lo, c.difference.hi}
                                                                  : nlohmann::ordered_json()},
                                {"mcnemar_p", c.p}, {"holm_p", c.p_holm}});
  if (!st.seed_groups.empty()) j["seed_groups"] = nlohmann::ordered_json::array();  // absent without: older tables stay as they were
  for (const auto& e : st.seed_groups)
    j["seed_groups"].push_back({{"group", e.group}, {"other", e.other}, {"scope", e.scope}, {"episodes", e.episodes},
                                {"per_seed", e.per_seed}, {"mean", e.mean.value}, {"ci", {e.mean.lo, e.mean.hi}},
                                {"sd", e.sd}, {"bootstrap_p", e.p}, {"holm_p", e.p_holm}});
  open_out(path) << j.dump(2) << "\n";
}

}  // namespace fn::eval
