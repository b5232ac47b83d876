// Maps the type names used in graph files to actor classes. Any library can
// add its own types, without editing the framework:
//
//   FEUDALNAV_REGISTER_ACTOR(MyActor, "MyActor", "what it does");
//
// Linked into a program, or loaded at run time from a shared library named in
// a graph's `plugins:` list. A library names itself for `feudalnav validate --list`
// by compiling its registrations with FEUDALNAV_ACTOR_LIBRARY="its name" defined
// (CMake: target_compile_definitions); otherwise its actors are listed as "plugins".
//
// A family of types shares a prefix and is made on first use from the rest of
// the name: `python:module.Class` names a class written in Python (python/),
// whose ports and parameters are known only once its module is imported.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "feudalnav/framework/actor.hpp"

namespace fn {

/// A clock a type declares for itself (as graph files write one: every/offset, on, hz).
struct DefaultClock {
  int every = 1;
  int offset = 0;
  std::string on;
  double hz = 0;
};

struct ActorClass {
  std::string type;
  std::string summary;
  std::string library;  ///< which library registered it (FEUDALNAV_ACTOR_LIBRARY), for listings
  std::function<std::unique_ptr<Actor>()> make;
  /// The clock of an actor whose graph gives it none (load_graph_file applies it); unset: every tick.
  std::optional<DefaultClock> clock;
};

/// Actor types named by a prefix and made on first use (see above).
struct ActorFamily {
  std::string prefix;   ///< e.g. "python:"
  std::string summary;  ///< for listings: what the rest of a name means
  std::string library;
  /// Makes the class of `type` (prefix included); `graph_file` is the file naming it, "" if none.
  /// Throws std::runtime_error saying why it cannot.
  std::function<ActorClass(const std::string& type, const std::string& graph_file)> resolve;
};

class ActorRegistry {
 public:
  static ActorRegistry& instance();
  void add(ActorClass c);
  void add_family(ActorFamily f);
  /// The class registered as `type`, or one of its family made earlier; nullptr if neither.
  const ActorClass* find(const std::string& type) const;
  /// The class of `type`, making it through its family on first use (kept for later calls).
  /// nullptr for a name that is neither registered nor of a family; throws std::runtime_error
  /// when its family cannot make it (a Python module that does not import, say).
  const ActorClass* resolve(const std::string& type, const std::string& graph_file);
  /// The family whose prefix starts `type`, or nullptr.
  const ActorFamily* family_of(const std::string& type) const;
  const std::vector<ActorFamily>& families() const { return families_; }
  /// The registered types (not a family's, which are open-ended).
  std::vector<std::string> types() const;
  /// dlopen()s a shared library whose static initialisers register actors.
  /// Throws std::runtime_error with dlerror()'s text on failure.
  void load_plugin(const std::string& path);

 private:
  mutable std::recursive_mutex mutex_;  // pipelines resolve on their own threads
  std::map<std::string, ActorClass> classes_;
  std::map<std::string, ActorClass> made_;  // by families, on first use
  std::vector<ActorFamily> families_;
};

struct RegisterActor {
  RegisterActor(const char* type, const char* summary, const char* library, std::function<std::unique_ptr<Actor>()> make) {
    ActorRegistry::instance().add({type, summary, library, std::move(make), std::nullopt});
  }
};

}  // namespace fn

#define FEUDALNAV_ACTOR_CONCAT_INNER(a, b) a##b
#define FEUDALNAV_ACTOR_CONCAT(a, b) FEUDALNAV_ACTOR_CONCAT_INNER(a, b)
#ifndef FEUDALNAV_ACTOR_LIBRARY
#define FEUDALNAV_ACTOR_LIBRARY "plugins"
#endif
#define FEUDALNAV_REGISTER_ACTOR(CLASS, TYPE, SUMMARY)                                            \
  static ::fn::RegisterActor FEUDALNAV_ACTOR_CONCAT(feudalnav_actor_registration_, __LINE__)( \
      TYPE, SUMMARY, FEUDALNAV_ACTOR_LIBRARY, [] { return std::unique_ptr<::fn::Actor>(new CLASS()); })
