// The error of a request that cannot be carried out as asked: a bad option, a
// config naming no graph, shards that do not fit together. The command line
// turns it into exit status 2 with its one-line message (other errors exit 1),
// wherever in the libraries it is thrown.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace fn {

/// Thrown for a usage error found after parsing; the message says what is wrong.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// "1 episode", "3 episodes": a count with its noun, in the singular for one;
/// `plural` for a noun that does not just add an s ("trajectories").
inline std::string counted(std::size_t n, const std::string& noun, const std::string& plural = "") {
  return std::to_string(n) + " " + (n == 1 ? noun : plural.empty() ? noun + "s" : plural);
}

}  // namespace fn
