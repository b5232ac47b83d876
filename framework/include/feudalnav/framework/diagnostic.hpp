// Errors about user input (graph files, parameters) that point at the place
// in the file and say how to fix it.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace fn {

/// A place in a source file; line and column are 1-based, 0 when unknown.
struct SourceLocation {
  SourceLocation() = default;
  SourceLocation(std::string f, int l, int c) : file(std::move(f)), line(l), column(c) {}
  /// A place on the command line (`--set A.P=V`), not in a file: `file` holds the option.
  static SourceLocation command_line(std::string option) {
    SourceLocation at(std::move(option), 0, 0);
    at.on_command_line = true;
    return at;
  }
  std::string file;
  int line = 0;
  int column = 0;
  bool on_command_line = false;  ///< a mistake of the command line (exit 2), not of a file (exit 1)
  std::string str() const;  ///< "file:line:column"
};

/// One problem: where, what, and how to fix it.
struct Diagnostic {
  Diagnostic() = default;
  Diagnostic(SourceLocation w, std::string m, std::string f = "")
      : where(std::move(w)), message(std::move(m)), fix(std::move(f)) {}
  SourceLocation where;
  std::string message;
  std::string fix;  ///< may be empty
  /// "file:line:col: error: message (fix: ...)", with control characters and
  /// invisible Unicode format characters (bidi overrides, zero-width spaces)
  /// escaped as \xNN, so a message shows what the file holds.
  std::string str() const;
};

/// Thrown when a graph (or its parameters) is invalid; carries every problem found.
class GraphError : public std::runtime_error {
 public:
  explicit GraphError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace fn
