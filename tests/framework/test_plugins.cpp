// A graph names a shared library in `plugins:`; its actors become available.
#include <gtest/gtest.h>

#include "feudalnav/framework/executor.hpp"

namespace {

TEST(Plugins, AGraphLoadsItsActorLibrary) {
  auto g = fn::parse_graph(std::string("name: p\nmax_ticks: 4\nplugins: [") + FEUDALNAV_TEST_PLUGIN +
                               "]\nactors:\n  t: {type: PluginTripler}\n",
                           "plugin.yaml");
  fn::ExecutorOptions o;
  o.threads = 1;
  fn::Executor ex(g, o);
  const auto r = ex.run(fn::make_episodes(1, 1));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].numbers.at("tripled"), 9.0);
}

TEST(Plugins, AMissingLibraryIsAGraphError) {
  auto g = fn::parse_graph("name: p\nplugins: [/nonexistent/libnothing.so]\nactors:\n  a: {type: Counter}\n", "plugin.yaml");
  try {
    fn::validate_graph(g);
    FAIL();
  } catch (const fn::GraphError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot load actor plugin /nonexistent/libnothing.so"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("plugin.yaml:2:"), std::string::npos) << "no line of the plugins entry: " << e.what();
  }
}

}  // namespace
