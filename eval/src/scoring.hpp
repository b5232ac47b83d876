// What the table's statistics read from a record (stats.cpp, seed_groups.cpp):
// its success, and whether its category lies in a scope.
#pragma once

#include <string>

#include "feudalnav/eval/results.hpp"

namespace fn::eval {

/// "all", or a path type ("straight", "curved") that `category` ("straight_easy", ...) begins with.
inline bool in_scope(const std::string& scope, const std::string& category) {
  return scope == "all" || category.rfind(scope + "_", 0) == 0;
}

/// 1 for a success, else 0 (a record without one counts as a failure).
inline double success_of(const BenchRecord& r) {
  const auto s = r.numbers.find("success");
  return s != r.numbers.end() && s->second > 0.5 ? 1.0 : 0.0;
}

}  // namespace fn::eval
