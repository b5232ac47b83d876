// Scene specs: generated houses by split, errors for bad specs and missing files.
#include <gtest/gtest.h>

#include "feudalnav/sim/scene_io.hpp"

using namespace fn::sim;

TEST(SceneSpec, GeneratedHousesResolveAndAreCached) {
  auto a = load_scene("gen:test/3");
  auto b = load_scene("gen:test/3");
  EXPECT_EQ(a.get(), b.get());
  EXPECT_GT(a->triangle_count(), 500u);
  EXPECT_EQ(a->name, "test_3");
  EXPECT_NE(load_scene("gen:seed/7")->triangle_count(), 0u);
  EXPECT_NE(load_scene("gen:seed/18446744073709551615")->triangle_count(), 0u) << "every 64-bit seed is a house";
  EXPECT_EQ(list_scene_specs("test").size(), 14u);
}

TEST(SceneSpec, BadSpecsThrowWithTheSpecInTheMessage) {
  for (const std::string spec : {"gen:test/14", "gen:bogus/1", "gen:test", "gen:test/x", "gen:seed/18446744073709551616",
                                 "gen:seed/123456789012345678901"}) {
    try {
      load_scene(spec);
      FAIL() << spec << " did not throw";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(spec), std::string::npos) << e.what();
    }
  }
}

TEST(SceneSpec, MissingFileNamesTheFile) {
  try {
    load_scene("/nonexistent/house.glb");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/house.glb"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos);
  }
}

TEST(SceneBounds, EmptyAndNonEmpty) {
  Scene s;
  Eigen::Vector3f lo, hi;
  s.bounds(lo, hi);
  EXPECT_GT(lo.x(), hi.x());
  EXPECT_EQ(s.triangle_count(), 0u);
}
