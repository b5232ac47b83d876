#include "args.hpp"

#include <cstdlib>
#include <iostream>
#include <sstream>

namespace fn::tools {

Args::Args(std::string usage, std::string description)
    : usage_(std::move(usage)), description_(std::move(description)) {}

Args& Args::option(const std::string& name, const std::string& help, const std::string& default_value) {
  options_.push_back({name, help, default_value, false});
  return *this;
}

Args& Args::repeated(const std::string& name, const std::string& help) {
  options_.push_back({name, help, "", false, true});
  return *this;
}

std::vector<std::string> Args::get_all(const std::string& name) const {
  auto it = lists_.find(name);
  return it == lists_.end() ? std::vector<std::string>() : it->second;
}

Args& Args::flag(const std::string& name, const std::string& help) {
  options_.push_back({name, help, "", true});
  return *this;
}

Args& Args::positional(const std::string& name, const std::string& help, bool optional) {
  positionals_.emplace_back(name, help);
  positional_optional_.push_back(optional);
  return *this;
}

bool Args::parse(const std::vector<std::string>& argv) {
  for (const auto& o : options_)
    if (!o.is_flag && !o.default_value.empty()) values_[o.name] = o.default_value;
  std::size_t next_positional = 0;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "-h" || a == "--help") {
      std::cout << help();
      return false;
    }
    if (a.rfind("--", 0) == 0) {
      std::string name = a.substr(2), value;
      bool inline_value = false;
      if (auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        inline_value = true;
      }
      const Spec* spec = nullptr;
      for (const auto& o : options_)
        if (o.name == name) spec = &o;
      if (!spec) throw UsageError("unknown option --" + name + " (see --help)");
      if (spec->is_flag) {
        if (inline_value) throw UsageError("--" + name + " is a flag and takes no value");
        values_[name] = "1";
      } else {
        if (!inline_value) {
          if (i + 1 >= argv.size()) throw UsageError("--" + name + " needs a value");
          value = argv[++i];
        }
        values_[name] = value;
        if (spec->repeated) lists_[name].push_back(value);
      }
      continue;
    }
    if (next_positional >= positionals_.size()) throw UsageError("unexpected argument '" + a + "' (see --help)");
    values_[positionals_[next_positional++].first] = a;
  }
  for (std::size_t p = next_positional; p < positionals_.size(); ++p)
    if (!positional_optional_[p]) throw UsageError("missing argument " + positionals_[p].first + " (see --help)");
  return true;
}

std::string Args::get(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::string() : it->second;
}

bool Args::has(const std::string& name) const { return values_.count(name) && !values_.at(name).empty(); }

bool Args::flag_set(const std::string& name) const { return values_.count(name) > 0; }

int Args::get_int(const std::string& name) const {
  const std::string v = get(name);
  char* end = nullptr;
  long x = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0') throw UsageError("--" + name + " expects an integer, got '" + v + "'");
  return static_cast<int>(x);
}

double Args::get_double(const std::string& name) const {
  const std::string v = get(name);
  char* end = nullptr;
  double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0') throw UsageError("--" + name + " expects a number, got '" + v + "'");
  return x;
}

std::string Args::help() const {
  std::ostringstream out;
  out << "usage: " << usage_ << "\n\n" << description_ << "\n";
  if (!positionals_.empty()) {
    out << "\narguments:\n";
    for (const auto& [n, h] : positionals_) out << "  " << n << "\n      " << h << "\n";
  }
  out << "\noptions:\n";
  for (const auto& o : options_) {
    out << "  --" << o.name << (o.is_flag ? "" : " VALUE") << (o.repeated ? " (repeatable)" : "") << "\n      " << o.help;
    if (!o.default_value.empty()) out << " (default: " << o.default_value << ")";
    out << "\n";
  }
  out << "  --help\n      show this help\n";
  return out.str();
}

}  // namespace fn::tools
