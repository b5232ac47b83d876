#include "feudalnav/framework/registry.hpp"

#include <dlfcn.h>

#include <stdexcept>

#include "feudalnav/framework/messages.hpp"

namespace fn {

ActorRegistry& ActorRegistry::instance() {
  static ActorRegistry r;
  register_framework_messages();
  return r;
}

void ActorRegistry::add(ActorClass c) { classes_[c.type] = std::move(c); }

const ActorClass* ActorRegistry::find(const std::string& type) const {
  auto it = classes_.find(type);
  return it == classes_.end() ? nullptr : &it->second;
}

std::vector<std::string> ActorRegistry::types() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : classes_) out.push_back(k);
  return out;
}

void ActorRegistry::load_plugin(const std::string& path) {
  // RTLD_NODELETE: actors made by the plugin may outlive any handle we keep.
  if (!dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE))
    throw std::runtime_error("cannot load actor plugin " + path + ": " + dlerror());
}

InputBase* Actor::find_input(const std::string& name) const {
  for (auto* p : inputs_)
    if (p->name() == name) return p;
  return nullptr;
}
OutputBase* Actor::find_output(const std::string& name) const {
  for (auto* p : outputs_)
    if (p->name() == name) return p;
  return nullptr;
}
ParamBase* Actor::find_param(const std::string& name) const {
  for (auto* p : params_)
    if (p->name() == name) return p;
  return nullptr;
}

}  // namespace fn
