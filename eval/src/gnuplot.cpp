#include "feudalnav/eval/gnuplot.hpp"

#include <sys/wait.h>

#include <cstdio>

namespace fn::eval {

namespace {
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

std::string gnuplot_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string run_gnuplot(const std::string& script) {
  const std::string command = "gnuplot " + shell_quoted(script) + " 2>&1";
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return "cannot start gnuplot";
  std::string output;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p)) output += buf;
  const int status = ::pclose(p);
  if (status != 0)
    return output.find("not found") != std::string::npos || WEXITSTATUS(status) == 127
               ? "gnuplot is not installed (Debian: apt-get install gnuplot-nox)"
               : "gnuplot failed on " + script + ": " + output;
  return "";
}

}  // namespace fn::eval
