#include "feudalnav/eval/chart.hpp"

#include "feudalnav/eval/gnuplot.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace fn::eval {
namespace {

/// A data block: one line per column, then (value, lo, hi) per graph.
void data_block(std::ofstream& out, const std::string& name, const BenchTable& table, bool success) {
  out << "$" << name << " << EOD\n";
  for (std::size_t c = 0; c < table_columns().size(); ++c) {
    out << gnuplot_quoted(table_columns()[c].title);
    for (const auto& row : table.rows) {
      const Interval& i = success ? row.cells[c].success : row.cells[c].spl;
      char buf[96];
      std::snprintf(buf, sizeof buf, " %.3f %.3f %.3f", i.value, i.lo, i.hi);
      out << buf;
    }
    out << "\n";
  }
  out << "EOD\n";
}

void panel(std::ofstream& out, const std::string& block, const std::string& ylabel, const BenchTable& table) {
  out << "set ylabel " << gnuplot_quoted(ylabel) << "\nplot ";
  for (std::size_t g = 0; g < table.rows.size(); ++g) {
    const std::size_t col = 2 + 3 * g;
    out << (g ? ", \\\n     " : "") << "$" << block << " using " << col << ":" << col + 1 << ":" << col + 2
        << " title " << gnuplot_quoted(table.rows[g].graph + (table.rows[g].reads_ground_truth ? " (ground truth)" : ""));
  }
  out << "\n";
}

}  // namespace

std::string write_chart(const BenchTable& table, const std::string& script, const std::string& png) {
  {
    std::ofstream out(script, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + script);
    out << "# gnuplot script of the benchmark chart; redraw with: gnuplot " << script << "\n"
        << "set terminal pngcairo size 1400,900 font 'sans,11' noenhanced\n"
        << "set output " << gnuplot_quoted(png) << "\n";
    data_block(out, "SUCC", table, true);
    data_block(out, "SPL", table, false);
    out << "set multiplot layout 2,1 title "
        << gnuplot_quoted(table.name + ": " + std::to_string(table.per_category) + " episodes per category" +
                          (table.scope.empty() ? "" : " (" + table.scope + ")") + ", bars = 95 % intervals")
        << "\nset style data histograms\nset style histogram errorbars gap 2 lw 1\n"
        << "set style fill solid 0.8 border -1\nset boxwidth 0.9\nset yrange [0:105]\nset grid ytics\nset bmargin 4\n"
        << "set key outside top center horizontal\nset xtics nomirror (";
    // Two-line labels ("Straight" over "easy"): one line each is too wide for nine columns.
    for (std::size_t c = 0; c < table_columns().size(); ++c) {
      std::string title = table_columns()[c].title;
      if (const auto sp = title.find(' '); sp != std::string::npos) title[sp] = '\n';
      out << (c ? ", " : "") << gnuplot_quoted(title) << " " << c;
    }
    out << ")\n";
    panel(out, "SUCC", "Success (%)", table);
    out << "unset key\n";  // one legend, above the first panel
    panel(out, "SPL", "SPL (%)", table);
    out << "unset multiplot\n";
  }
  return run_gnuplot(script);
}

}  // namespace fn::eval
