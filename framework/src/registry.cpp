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

void ActorRegistry::add(ActorClass c) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  classes_[c.type] = std::move(c);
}

void ActorRegistry::add_family(ActorFamily f) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  families_.push_back(std::move(f));
}

const ActorClass* ActorRegistry::find(const std::string& type) const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (auto it = classes_.find(type); it != classes_.end()) return &it->second;
  if (auto it = made_.find(type); it != made_.end()) return &it->second;
  return nullptr;
}

const ActorFamily* ActorRegistry::family_of(const std::string& type) const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  for (const auto& f : families_)
    if (type.compare(0, f.prefix.size(), f.prefix) == 0) return &f;
  return nullptr;
}

const ActorClass* ActorRegistry::resolve(const std::string& type, const std::string& graph_file) {
  // Held while the family makes the class: two pipelines naming the same new type make it once.
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (const ActorClass* c = find(type)) return c;
  const ActorFamily* f = family_of(type);
  if (!f) return nullptr;
  ActorClass made = f->resolve(type, graph_file);
  made.type = type;
  if (made.library.empty()) made.library = f->library;
  return &made_.emplace(type, std::move(made)).first->second;
}

std::vector<std::string> ActorRegistry::types() const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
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
