// Actor parameters, declared by the actor as members and filled from the
// graph file before configure():
//
//   Param<double> beta{this, "beta", 0.7, "keypoint confidence to accept the goal", Range{0.0, 1.0}};
//   Param<std::string> model{this, "model", Required{}, "weights file"};
//   Param<std::string> policy{this, "policy", "sample", "how a choice is made", OneOf{{"sample", "argmax"}}};
//
// The loader checks type, range, required and unknown keys, and reports each
// error at the parameter's place in the file.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "feudalnav/framework/diagnostic.hpp"

namespace fn {

class Actor;

/// A parameter value as written in the graph file: a scalar or a list of scalars.
struct ParamValue {
  bool is_list = false;
  std::string scalar;
  std::vector<std::string> list;
  SourceLocation where;
};

/// Inclusive numeric bounds.
struct Range {
  double min, max;
};
/// Marks a parameter without default.
struct Required {};
/// The words a string parameter may take (an enum written as text): any other is refused at the
/// graph's file:line with the list, before anything runs.
struct OneOf {
  std::vector<std::string> words;
};

/// Type-erased parameter, as the framework sees it.
class ParamBase {
 public:
  ParamBase(Actor* owner, std::string name, std::string help, bool required);
  virtual ~ParamBase() = default;
  const std::string& name() const { return name_; }
  const std::string& help() const { return help_; }
  bool required() const { return required_; }
  bool is_set() const { return set_; }
  /// "double", "int", "bool", "string", "list<double>", ...
  virtual std::string type_name() const = 0;
  /// Default value as text, "" if required.
  virtual std::string default_text() const = 0;
  /// Parses and checks `v`; returns "" on success, else the reason.
  std::string assign(const ParamValue& v);

 protected:
  virtual std::string parse(const ParamValue& v) = 0;

 private:
  std::string name_, help_;
  bool required_;
  bool set_ = false;
};

namespace param_detail {
std::string parse_scalar(const std::string& s, double& out);
std::string parse_scalar(const std::string& s, std::int64_t& out);
std::string parse_scalar(const std::string& s, int& out);
std::string parse_scalar(const std::string& s, bool& out);
std::string parse_scalar(const std::string& s, std::string& out);
template <class T> const char* name_of();
template <> inline const char* name_of<double>() { return "double"; }
template <> inline const char* name_of<std::int64_t>() { return "int"; }
template <> inline const char* name_of<int>() { return "int"; }
template <> inline const char* name_of<bool>() { return "bool"; }
template <> inline const char* name_of<std::string>() { return "string"; }
std::string to_text(double v);
std::string to_text(std::int64_t v);
std::string to_text(int v);
std::string to_text(bool v);
std::string to_text(const std::string& v);
}  // namespace param_detail

/// A parameter of scalar type T (double, int, int64_t, bool, std::string) or
/// std::vector of one of them.
template <class T>
class Param : public ParamBase {
 public:
  Param(Actor* owner, std::string name, T default_value, std::string help, std::optional<Range> range = {})
      : ParamBase(owner, std::move(name), std::move(help), false), value_(std::move(default_value)), range_(range) {}
  Param(Actor* owner, std::string name, Required, std::string help, std::optional<Range> range = {})
      : ParamBase(owner, std::move(name), std::move(help), true), value_(), range_(range) {}
  /// A string parameter that takes one of `choices`' words (`default_value` among them).
  Param(Actor* owner, std::string name, T default_value, std::string help, OneOf choices)
      : ParamBase(owner, std::move(name), std::move(help), false), value_(std::move(default_value)), choices_(std::move(choices.words)) {
    static_assert(std::is_same_v<T, std::string>, "OneOf is for string parameters");
  }

  const T& operator*() const { return value_; }
  const T* operator->() const { return &value_; }
  const T& get() const { return value_; }

  std::string type_name() const override {
    if (choices_.empty()) return param_detail::name_of<T>();
    std::string words;
    for (const auto& w : choices_) words += (words.empty() ? "" : "|") + w;
    return words;
  }
  std::string default_text() const override { return required() ? "" : param_detail::to_text(value_); }

 protected:
  std::string parse(const ParamValue& v) override {
    if (v.is_list) return "expected a " + type_name() + ", got a list";
    T parsed{};
    if (std::string e = param_detail::parse_scalar(v.scalar, parsed); !e.empty()) return e;
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      if (range_ && (double(parsed) < range_->min || double(parsed) > range_->max))
        return "value " + v.scalar + " is outside [" + param_detail::to_text(range_->min) + ", " +
               param_detail::to_text(range_->max) + "]";
    }
    if constexpr (std::is_same_v<T, std::string>) {
      if (!choices_.empty() && std::find(choices_.begin(), choices_.end(), parsed) == choices_.end()) {
        std::string words;
        for (const auto& w : choices_) words += (words.empty() ? "" : ", ") + w;
        return "'" + parsed + "' is not one of: " + words;
      }
    }
    value_ = parsed;
    return "";
  }

 private:
  T value_;
  std::optional<Range> range_;
  std::vector<std::string> choices_;  ///< OneOf's words; empty = any value of T
};

template <class E>
class Param<std::vector<E>> : public ParamBase {
 public:
  Param(Actor* owner, std::string name, std::vector<E> default_value, std::string help)
      : ParamBase(owner, std::move(name), std::move(help), false), value_(std::move(default_value)) {}
  Param(Actor* owner, std::string name, Required, std::string help)
      : ParamBase(owner, std::move(name), std::move(help), true) {}
  const std::vector<E>& operator*() const { return value_; }
  const std::vector<E>& get() const { return value_; }
  std::string type_name() const override { return std::string("list<") + param_detail::name_of<E>() + ">"; }
  std::string default_text() const override {
    std::string s = "[";
    for (std::size_t i = 0; i < value_.size(); ++i) s += (i ? ", " : "") + param_detail::to_text(value_[i]);
    return s + "]";
  }

 protected:
  std::string parse(const ParamValue& v) override {
    if (!v.is_list) return "expected a " + type_name() + " such as [1, 2], got '" + v.scalar + "'";
    std::vector<E> out(v.list.size());
    for (std::size_t i = 0; i < v.list.size(); ++i)
      if (std::string e = param_detail::parse_scalar(v.list[i], out[i]); !e.empty())
        return "element " + std::to_string(i) + ": " + e;
    value_ = std::move(out);
    return "";
  }

 private:
  std::vector<E> value_;
};

}  // namespace fn
