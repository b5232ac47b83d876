// Command-line parsing over CLI11, shared by every subcommand so that they all
// behave alike: `--name value` or `--name=value`, `--help`, exit 2 with a
// one-line message for an unknown option or a bad value. The options that
// several commands share are declared here once.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <stdexcept>

#include "feudalnav/framework/usage_error.hpp"

namespace fn::tools {

using fn::UsageError;  // exit 2 (feudalnav/framework/usage_error.hpp)
using fn::counted;

/// Runs `body`, turning UsageError into exit 2 and other exceptions into exit 1,
/// each with a one-line message on stderr.
int guarded(const char* command, const std::function<int()>& body);


}  // namespace fn::tools

namespace fn::tools::cli {

/// A CLI11 app for `feudalnav NAME`, with `description` at the top of --help.
std::unique_ptr<CLI::App> make_app(const std::string& name, const std::string& description);

/// Parses `argv` (the words after the subcommand) and then runs `body` through
/// guarded(): --help prints and returns 0, a usage error prints one line and
/// returns 2, an exception from `body` returns 1 (UsageError: 2).
int run(const std::string& name, CLI::App& app, const std::vector<std::string>& argv, const std::function<int()>& body);

/// Validators whose messages say what was expected ("expects an integer, got 'x'").
extern const CLI::Validator Integer;
extern const CLI::Validator Number;
/// A 64-bit unsigned integer (a seed): no sign, below 2^64.
extern const CLI::Validator Unsigned64;
/// An integer in [lo, hi]; out of range says the range ("expects an integer in [0, 1024], got -1").
CLI::Validator integer_in(long long lo, long long hi);
/// A number in [lo, hi]; `lo_open` / `hi_open` leave out that end.
CLI::Validator number_in(double lo, double hi, bool lo_open = false, bool hi_open = false);

// Options several commands share. Each returns the option for further tuning.
CLI::Option* seed(CLI::App& app, std::uint64_t& value, const std::string& help = "run seed: fixes every episode's seed");
CLI::Option* threads(CLI::App& app, int& value);
/// A --threads value for a command that starts its own threads: 0 is this machine's cores.
int thread_count(int requested);
CLI::Option* pipelines(CLI::App& app, int& value);
CLI::Option* episodes(CLI::App& app, int& value, const std::string& help = "number of episodes");
CLI::Option* out(CLI::App& app, std::string& value, const std::string& help);
CLI::Option* sets(CLI::App& app, std::vector<std::string>& values);
CLI::Option* quiet(CLI::App& app, bool& value, const std::string& help = "no per-episode progress lines");
CLI::Option* domain(CLI::App& app, int& value);
CLI::Option* integer(CLI::App& app, const std::string& name, int& value, const std::string& help);
CLI::Option* number(CLI::App& app, const std::string& name, double& value, const std::string& help);

}  // namespace fn::tools::cli
