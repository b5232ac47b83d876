// A small, strict command-line parser shared by every subcommand so that they
// all behave alike: `--name value` or `--name=value`, flags, positionals,
// `--help`, and a clear error for anything unknown.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli.hpp"  // UsageError, guarded()

namespace fn::tools {


class Args {
 public:
  /// `usage` is the first help line ("feudalnav render SCENE [options]").
  Args(std::string usage, std::string description);

  /// Declares an option that takes a value, with its default ("" = none).
  Args& option(const std::string& name, const std::string& help, const std::string& default_value = "");
  /// Declares an option that may be given several times.
  Args& repeated(const std::string& name, const std::string& help);
  /// Every value of a repeated option, in order.
  std::vector<std::string> get_all(const std::string& name) const;
  /// Declares a boolean flag.
  Args& flag(const std::string& name, const std::string& help);
  /// Declares a positional argument (required unless `optional`).
  Args& positional(const std::string& name, const std::string& help, bool optional = false);

  /// Parses; returns false when --help was asked (help already printed).
  /// Throws UsageError on unknown options, missing values or positionals.
  bool parse(const std::vector<std::string>& argv);

  std::string get(const std::string& name) const;
  bool has(const std::string& name) const;  ///< flag set, or option given / defaulted non-empty
  int get_int(const std::string& name) const;
  double get_double(const std::string& name) const;
  bool flag_set(const std::string& name) const;
  std::string help() const;

 private:
  struct Spec {
    std::string name, help, default_value;
    bool is_flag = false;
    bool repeated = false;
  };
  std::map<std::string, std::vector<std::string>> lists_;
  std::string usage_, description_;
  std::vector<Spec> options_;
  std::vector<std::pair<std::string, std::string>> positionals_;
  std::vector<bool> positional_optional_;
  std::map<std::string, std::string> values_;
};


}  // namespace fn::tools
