// Charts are drawn by gnuplot from a script written beside the PNG, so that a
// user can restyle and redraw them by hand.
#pragma once

#include <string>

namespace fn::eval {

/// Runs gnuplot on `script`. Returns "" on success, else why there is no
/// chart (gnuplot missing, or its error output).
std::string run_gnuplot(const std::string& script);

/// `s` quoted for a gnuplot string ("...", with \n for newlines).
std::string gnuplot_quoted(const std::string& s);

}  // namespace fn::eval
