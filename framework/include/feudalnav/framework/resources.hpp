// Read-only state shared between the pipelines of one executor (scene BVHs,
// network weights): built once under its key, then handed out as shared_ptr
// to const. Also where actors find the executor's CoreGate (core_gate.hpp).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace fn {

class CoreGate;

class Resources {
 public:
  /// Returns the resource under `key`, building it with `make` the first time.
  /// Thread-safe; `make` runs at most once per key.
  template <class T>
  std::shared_ptr<const T> get(const std::string& key, const std::function<std::shared_ptr<const T>()>& make) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = items_.find(key);
    if (it != items_.end()) return std::static_pointer_cast<const T>(it->second);
    std::shared_ptr<const T> made = make();
    items_[key] = made;
    return made;
  }
  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return items_.size();
  }
  /// The executor's gate over its cores when its pipelines share them (then
  /// actors may batch work across pipelines through it); null otherwise.
  CoreGate* core_gate() const { return gate_; }
  void set_core_gate(CoreGate* gate) { gate_ = gate; }

 private:
  CoreGate* gate_ = nullptr;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const void>> items_;
};

}  // namespace fn
