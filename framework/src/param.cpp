#include "feudalnav/framework/param.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "feudalnav/framework/actor.hpp"

namespace fn {

ParamBase::ParamBase(Actor* owner, std::string name, std::string help, bool required)
    : name_(std::move(name)), help_(std::move(help)), required_(required) {
  owner->add_param(this);
}

std::string ParamBase::assign(const ParamValue& v) {
  std::string e = parse(v);
  if (e.empty()) set_ = true;
  return e;
}

namespace param_detail {

std::string parse_scalar(const std::string& s, double& out) {
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(out)) return "expected a number, got '" + s + "'";
  return "";
}

std::string parse_scalar(const std::string& s, std::int64_t& out) {
  char* end = nullptr;
  errno = 0;
  long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno == ERANGE) return "expected an integer, got '" + s + "'";
  out = v;
  return "";
}

std::string parse_scalar(const std::string& s, int& out) {
  std::int64_t v;
  if (std::string e = parse_scalar(s, v); !e.empty()) return e;
  if (v < INT32_MIN || v > INT32_MAX) return "integer " + s + " out of range";
  out = int(v);
  return "";
}

std::string parse_scalar(const std::string& s, bool& out) {
  if (s == "true" || s == "True" || s == "yes" || s == "on") return out = true, "";
  if (s == "false" || s == "False" || s == "no" || s == "off") return out = false, "";
  return "expected true or false, got '" + s + "'";
}

std::string parse_scalar(const std::string& s, std::string& out) {
  out = s;
  return "";
}

std::string to_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
std::string to_text(std::int64_t v) { return std::to_string(v); }
std::string to_text(int v) { return std::to_string(v); }
std::string to_text(bool v) { return v ? "true" : "false"; }
std::string to_text(const std::string& v) { return v; }

}  // namespace param_detail
}  // namespace fn
