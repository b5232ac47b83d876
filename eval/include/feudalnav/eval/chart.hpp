// The benchmark chart: success and SPL per column, one bar per graph with its
// 95 % interval, drawn by gnuplot (pngcairo) from a script written beside it
// (OUT/chart.gp) so that it can be restyled and redrawn by hand.
#pragma once

#include <string>

#include "feudalnav/eval/table.hpp"

namespace fn::eval {

/// Writes `script` and runs gnuplot on it to make `png`. Returns "" on
/// success, else why there is no chart (gnuplot missing or failing).
std::string write_chart(const BenchTable& table, const std::string& script, const std::string& png);

}  // namespace fn::eval
