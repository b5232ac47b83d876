// Reading a YAML file the project's way, for every file a user writes by hand:
// each problem at its file:line:column with a fix, unknown and repeated keys
// refused (a typo is never silently ignored), parameter values read alike.
// The graph loader and bench configs (eval/) read through it. It includes
// yaml-cpp, so only their sources include it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "feudalnav/framework/diagnostic.hpp"
#include "feudalnav/framework/param.hpp"

namespace fn {

class YamlReader {
 public:
  /// `file` names the text in every diagnostic.
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  /// Where `n` starts (line and column from 1), or the file alone for a node with no place.
  SourceLocation at(const YAML::Node& n) const;
  /// Records a problem at `n`; `fix` says what to write instead.
  void error(const YAML::Node& n, std::string message, std::string fix = "");

  /// Every key of `map` must be one of `known` and appear once; keys that are lists or maps are refused.
  void check_keys(const YAML::Node& map, const std::set<std::string>& known, const std::string& what);
  /// For a map whose keys are the user's own (`set: {ACTOR.PARAM: ...}`): no key twice, none a list or map.
  void check_unique_keys(const YAML::Node& map, const std::string& what);
  /// A parameter value as graphs and bench configs write it: a scalar, a list of scalars, or empty.
  ParamValue param_value(const YAML::Node& n, const std::string& what = "a parameter");

  std::vector<Diagnostic>& diagnostics() { return diagnostics_; }
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

/// A path written in `file` (a graph, a bench config): relative to that file's folder when it
/// exists there, else as written (relative to the working directory). Absolute paths, paths
/// that do not exist beside the file, and `file` "" stay as they are.
std::string resolve_beside(const std::string& path, const std::string& file);

/// A parameter value written on the command line (`--set ACTOR.PARAM=VALUE`): `[a, b]` is a list,
/// anything else one scalar, as it is.
ParamValue param_value_from_text(const std::string& text, SourceLocation where);

}  // namespace fn
