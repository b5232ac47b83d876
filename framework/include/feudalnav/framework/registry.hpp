// Maps the type names used in graph files to actor classes. Any library can
// add its own types, without editing the framework:
//
//   FEUDALNAV_REGISTER_ACTOR(MyActor, "MyActor", "what it does");
//
// Linked into a program, or loaded at run time from a shared library named in
// a graph's `plugins:` list. A library names itself for `feudalnav validate --list`
// by compiling its registrations with FEUDALNAV_ACTOR_LIBRARY="its name" defined
// (CMake: target_compile_definitions); otherwise its actors are listed as "plugins".
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "feudalnav/framework/actor.hpp"

namespace fn {

struct ActorClass {
  std::string type;
  std::string summary;
  std::string library;  ///< which library registered it (FEUDALNAV_ACTOR_LIBRARY), for listings
  std::function<std::unique_ptr<Actor>()> make;
};

class ActorRegistry {
 public:
  static ActorRegistry& instance();
  void add(ActorClass c);
  const ActorClass* find(const std::string& type) const;
  std::vector<std::string> types() const;
  /// dlopen()s a shared library whose static initialisers register actors.
  /// Throws std::runtime_error with dlerror()'s text on failure.
  void load_plugin(const std::string& path);

 private:
  std::map<std::string, ActorClass> classes_;
};

struct RegisterActor {
  RegisterActor(const char* type, const char* summary, const char* library, std::function<std::unique_ptr<Actor>()> make) {
    ActorRegistry::instance().add({type, summary, library, std::move(make)});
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
