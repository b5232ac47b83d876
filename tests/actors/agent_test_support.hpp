// Shared by the actor tests: a few NRNS episodes on one generated test house
// (made once per test binary), graph loading with small frames, running.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <map>
#include <string>

#include "feudalnav/framework/executor.hpp"
#include "feudalnav/sim/episodes.hpp"
#include "feudalnav/sim/navigation.hpp"
#include "feudalnav/sim/raycast.hpp"
#include "feudalnav/sim/scene_io.hpp"

namespace fn::test {

inline const std::string& episode_file() {
  static const std::string path = [] {
    const std::string p = ::testing::TempDir() + "/actors_eps_" + std::to_string(getpid()) + ".json.gz";
    auto scene = std::make_shared<const fn::sim::RayScene>(fn::sim::load_scene("gen:test/0"));
    const auto grid = fn::sim::NavGrid::build(*scene);
    fn::sim::EpisodeGenerator gen(grid, fn::sim::EpisodeProtocol::paper(), fn::sim::scene_id_for("gen:test/0"), 5);
    auto eps = gen.generate({1, 1, 0, 1, 1, 0}, 4000);
    fn::sim::write_episodes(p, eps);
    return p;
  }();
  return path;
}

/// Sets a parameter of an actor of `g` (like `run --set`).
inline void set_param(fn::GraphSpec& g, const std::string& actor, const std::string& key, const std::string& value) {
  for (auto& a : g.actors)
    if (a.name == actor) {
      fn::ParamValue v;
      v.scalar = value;
      a.params[key] = v;
      return;
    }
  ADD_FAILURE() << "no actor " << actor;
}

/// A graph on the test episodes with 160 x 120 frames; `params` sets more
/// ("actor.param" -> value) before validation.
inline fn::GraphSpec graph_on_test_episodes(fn::GraphSpec g, const std::map<std::string, std::string>& params = {}) {
  for (auto& a : g.actors)
    if (a.type == "ImageGoalSim") {
      set_param(g, a.name, "episodes", episode_file());
      set_param(g, a.name, "width", "160");  // small frames: fast tests
      set_param(g, a.name, "height", "120");
    }
  for (const auto& [k, v] : params) set_param(g, k.substr(0, k.find('.')), k.substr(k.find('.') + 1), v);
  fn::validate_graph(g);
  return g;
}

inline fn::GraphSpec graph_on_test_episodes(const std::string& yaml, const std::map<std::string, std::string>& params = {}) {
  return graph_on_test_episodes(fn::parse_graph(yaml, "test.yaml"), params);
}

inline std::vector<fn::EpisodeResult> run_graph(const fn::GraphSpec& g, int threads, int n = 4, int pipelines = 0) {
  fn::ExecutorOptions o;
  o.threads = threads;
  o.pipelines = pipelines;
  o.digest = true;
  fn::Executor ex(g, o);
  return ex.run(fn::make_episodes(n, 3));
}

}  // namespace fn::test
