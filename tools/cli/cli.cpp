#include "cli/cli.hpp"

#include "feudalnav/framework/executor.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <thread>

namespace fn::tools {

int guarded(const char* command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << "feudalnav " << command << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "feudalnav " << command << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace fn::tools

namespace fn::tools::cli {

namespace {
/// "" when `s` is a whole integer in [lo, hi], else what is wrong with it.
std::string integer_problem(const std::string& s, long long lo, long long hi) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0') return "expects an integer, got '" + s + "'";
  if (errno == ERANGE || v < lo || v > hi)
    return "expects an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + s;
  return "";
}
}  // namespace

const CLI::Validator Integer([](std::string& s) { return integer_problem(s, LLONG_MIN, LLONG_MAX); }, "");

const CLI::Validator Unsigned64(
    [](std::string& s) -> std::string {
      char* end = nullptr;
      errno = 0;
      std::strtoull(s.c_str(), &end, 10);
      if (s.empty() || *end != '\0' || s.find('-') != std::string::npos)
        return "expects a whole number >= 0, got '" + s + "'";
      if (errno == ERANGE) return "expects a number below 2^64, got " + s;
      return "";
    },
    "");

CLI::Validator integer_in(long long lo, long long hi) {
  return CLI::Validator([lo, hi](std::string& s) { return integer_problem(s, lo, hi); }, "");
}

CLI::Validator number_in(double lo, double hi, bool lo_open, bool hi_open) {
  return CLI::Validator(
      [lo, hi, lo_open, hi_open](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0') return "expects a number, got '" + s + "'";
        if (!(lo_open ? v > lo : v >= lo) || !(hi_open ? v < hi : v <= hi)) {
          std::ostringstream range;
          range << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
          return "expects a number in " + range.str() + ", got " + s;
        }
        return "";
      },
      "");
}

const CLI::Validator Number(
    [](std::string& s) -> std::string {
      char* end = nullptr;
      std::strtod(s.c_str(), &end);
      return s.empty() || *end != '\0' ? "expects a number, got '" + s + "'" : std::string();
    },
    "");

std::unique_ptr<CLI::App> make_app(const std::string& name, const std::string& description) {
  auto app = std::make_unique<CLI::App>(description, "feudalnav " + name);
  app->option_defaults()->always_capture_default();
  app->get_formatter()->column_width(32);
  return app;
}

int run(const std::string& name, CLI::App& app, const std::vector<std::string>& argv, const std::function<int()>& body) {
  std::vector<std::string> reversed(argv.rbegin(), argv.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "feudalnav " << name << ": " << e.what() << " (see --help)\n";
    return 2;
  }
  return guarded(name.c_str(), body);
}

CLI::Option* seed(CLI::App& app, std::uint64_t& value, const std::string& help) {
  return app.add_option("--seed", value, help)->check(Unsigned64);  // episode seeds use all 64 bits
}
CLI::Option* threads(CLI::App& app, int& value) {
  return app.add_option("--threads", value, "worker threads (0 = cores)")->check(integer_in(0, 1024));
}
int thread_count(int requested) {
  return resolve_threads(requested);
}
CLI::Option* pipelines(CLI::App& app, int& value) {
  return app.add_option("--pipelines", value, "graph instances (0 = threads)")->check(integer_in(0, 4096));
}
CLI::Option* episodes(CLI::App& app, int& value, const std::string& help) {
  return app.add_option("--episodes", value, help)->check(integer_in(1, INT_MAX));
}
CLI::Option* out(CLI::App& app, std::string& value, const std::string& help) { return app.add_option("--out", value, help); }
CLI::Option* sets(CLI::App& app, std::vector<std::string>& values) {
  // One value per --set: a following positional is never taken as a second one.
  return app.add_option("--set", values, "override a parameter: ACTOR.PARAM=VALUE (lists as [a, b]); repeatable")
      ->allow_extra_args(false)
      ->type_name("ACTOR.PARAM=VALUE")
      ->default_str("");
}
CLI::Option* quiet(CLI::App& app, bool& value, const std::string& help) { return app.add_flag("--quiet", value, help); }
CLI::Option* domain(CLI::App& app, int& value) {
  return app.add_option("--domain", value, "DDS domain id")->check(integer_in(0, 230));  // Cyclone DDS's range
}

CLI::Option* integer(CLI::App& app, const std::string& name, int& value, const std::string& help) {
  return app.add_option(name, value, help)->check(Integer);
}
CLI::Option* number(CLI::App& app, const std::string& name, double& value, const std::string& help) {
  return app.add_option(name, value, help)->check(Number);
}

}  // namespace fn::tools::cli
