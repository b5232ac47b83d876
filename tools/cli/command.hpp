// Subcommands of the `feudalnav` tool register themselves here, one file each
// (tools/WING/NAME.cpp), so adding a command never edits main.cpp.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace fn::tools {

/// A subcommand: `run(args)` gets the arguments after the subcommand name and
/// returns the process exit code (0 ok, 1 runtime failure, 2 usage error).
struct Command {
  std::string name;
  std::string summary;  ///< one line for `feudalnav --help`
  std::function<int(const std::vector<std::string>&)> run;
};

/// All registered subcommands by name.
std::map<std::string, Command>& commands();

/// Registers a command at static-initialisation time.
struct RegisterCommand {
  RegisterCommand(std::string name, std::string summary,
                  std::function<int(const std::vector<std::string>&)> run);
};

}  // namespace fn::tools

#define FEUDALNAV_CONCAT_INNER(a, b) a##b
#define FEUDALNAV_CONCAT(a, b) FEUDALNAV_CONCAT_INNER(a, b)
/// FEUDALNAV_COMMAND("render", "render a scene view to PNG", run_render);
#define FEUDALNAV_COMMAND(name, summary, function) \
  static ::fn::tools::RegisterCommand FEUDALNAV_CONCAT(feudalnav_command_, __LINE__)(name, summary, function)
