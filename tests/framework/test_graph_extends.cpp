// Graphs that extend another (`extends:`): what each edit key does to the base, and that every
// problem names the file and line it is in, in the base or in the graph that extends it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "feudalnav/framework/graph.hpp"

namespace {

namespace fs = std::filesystem;

/// A folder of graph files for one test: base.yaml (a counter feeding an accumulator, a second
/// counter beside them) and whatever the test writes next to it.
class GraphFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("extends-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "ablations");
    write("base.yaml",
          "name: base\n"
          "max_ticks: 20\n"
          "actors:\n"
          "  a: {type: Counter, params: {start: 1, step: 2}}\n"
          "  c: {type: Counter, params: {start: 5}}\n"
          "  b: {type: Accumulator, clock: {every: 2}}\n"
          "connect:\n"
          "  - a.count -> b.value\n"
          "  - {from: b.sum, to: a.feedback, delay: 1}\n");
  }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  /// The first diagnostic of loading and validating `file`, as "FILE:LINE: message".
  std::string first_error(const std::string& file) {
    try {
      fn::validate_graph(fn::load_graph_file(file));
    } catch (const fn::GraphError& e) {
      const fn::Diagnostic& d = e.diagnostics().front();
      return fs::path(d.where.file).filename().string() + ":" + std::to_string(d.where.line) + ": " + d.message;
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(GraphFolder, SetChangesOneParameterAndKeepsEverythingElseOfTheBase) {
  const std::string file = write("ablations/step.yaml", "extends: ../base.yaml\nname: step3\nset:\n  a.step: 3\n");
  const fn::GraphSpec g = fn::load_graph_file(file);
  fn::validate_graph(g);
  EXPECT_EQ(g.name, "step3");
  EXPECT_EQ(g.max_ticks, 20);
  ASSERT_EQ(g.actors.size(), 3u);
  EXPECT_EQ(g.actors[0].params.at("step").scalar, "3");
  EXPECT_EQ(g.actors[0].params.at("start").scalar, "1");
  EXPECT_EQ(g.actors[0].params.at("step").where.line, 4) << "the value's place is the extending file's";
  EXPECT_EQ(fs::path(g.actors[0].params.at("step").where.file).filename(), "step.yaml");
  EXPECT_EQ(fs::path(g.actors[0].params.at("start").where.file).filename(), "base.yaml");
  EXPECT_EQ(g.connections.size(), 2u);
  ASSERT_EQ(g.sources.size(), 2u);
  EXPECT_EQ(fs::path(g.sources[0]).filename(), "step.yaml");
  EXPECT_EQ(fs::path(g.sources[1]).filename(), "base.yaml");
}

TEST_F(GraphFolder, RemoveDropsTheActorWithItsConnectionsAndUnsetDropsAParameter) {
  const std::string file = write("less.yaml",
                                 "extends: base.yaml\nremove: [c]\nunset: [a.step]\n");
  const fn::GraphSpec g = fn::load_graph_file(file);
  fn::validate_graph(g);
  EXPECT_EQ(g.name, "base") << "no name: the base's";
  ASSERT_EQ(g.actors.size(), 2u);
  EXPECT_EQ(g.actors[0].name, "a");
  EXPECT_EQ(g.actors[1].name, "b");
  EXPECT_FALSE(g.actors[0].params.count("step"));
}

TEST_F(GraphFolder, AnActorGivenAgainIsReplacedInItsPlaceAndNewOnesAreAdded) {
  const std::string file = write("swap.yaml",
                                 "extends: base.yaml\n"
                                 "disconnect: [a.count -> b.value]\n"
                                 "actors:\n"
                                 "  a: {type: Counter, clock: {every: 3}}\n"
                                 "  d: {type: Accumulator}\n"
                                 "connect:\n"
                                 "  - c.count -> b.value\n"
                                 "  - a.count -> d.value\n");
  const fn::GraphSpec g = fn::load_graph_file(file);
  fn::validate_graph(g);
  ASSERT_EQ(g.actors.size(), 4u);
  EXPECT_EQ(g.actors[0].name, "a") << "replaced in place: firing-order ties stay the base's";
  EXPECT_EQ(g.actors[0].clock.every, 3);
  EXPECT_TRUE(g.actors[0].params.empty()) << "a replaced actor is the new one whole";
  EXPECT_EQ(g.actors[3].name, "d");
  ASSERT_EQ(g.connections.size(), 3u);
  EXPECT_EQ(g.connections[0].to.str(), "a.feedback");
  EXPECT_EQ(g.connections[1].from.str(), "c.count");
}

TEST_F(GraphFolder, AGraphCanExtendAGraphThatExtendsAnother) {
  write("mid.yaml", "extends: base.yaml\nname: mid\nset: {a.step: 4}\n");
  const std::string file = write("top.yaml", "extends: mid.yaml\nname: top\nset: {c.start: 7}\n");
  const fn::GraphSpec g = fn::load_graph_file(file);
  EXPECT_EQ(g.actors[0].params.at("step").scalar, "4");
  EXPECT_EQ(g.actors[1].params.at("start").scalar, "7");
  EXPECT_EQ(g.sources.size(), 3u);
}

TEST_F(GraphFolder, EditsOfWhatTheBaseDoesNotHaveAreRefusedInTheExtendingFile) {
  EXPECT_EQ(first_error(write("e1.yaml", "extends: base.yaml\nset:\n  z.step: 3\n")),
            "e1.yaml:3: set: the graph it extends has no actor 'z'");
  EXPECT_EQ(first_error(write("e2.yaml", "extends: base.yaml\nremove: [a, q]\n")),
            "e2.yaml:2: remove: the graph it extends has no actor 'q'");
  EXPECT_EQ(first_error(write("e3.yaml", "extends: base.yaml\n\nunset: [a.jitter]\n")),
            "e3.yaml:3: unset: actor 'a' of the graph it extends has no parameter 'jitter'");
  EXPECT_EQ(first_error(write("e4.yaml", "extends: base.yaml\ndisconnect: [c.count -> b.value]\n")),
            "e4.yaml:2: disconnect: the graph it extends has no connection c.count -> b.value");
  EXPECT_EQ(first_error(write("e5.yaml", "extends: base.yaml\nset: {a.stepp: 3}\n")),
            "e5.yaml:2: actor 'a' (Counter) has no parameter 'stepp'")
      << "a parameter set over the base is checked against its type like any other";
  EXPECT_EQ(first_error(write("e6.yaml", "name: x\nset: {a.step: 3}\nactors: {a: {type: Counter}}\n")),
            "e6.yaml:2: `set` changes the graph named by `extends`, and this graph extends none");
  EXPECT_EQ(first_error(write("e7.yaml", "extends: base.yaml\nset: {a.step: 3, a.step: 4}\n")),
            "e7.yaml:2: duplicate key 'a.step' in set");
}

TEST_F(GraphFolder, AProblemInTheBaseIsReportedInTheBaseAndWhereItIsExtended) {
  write("broken.yaml", "name: broken\nactors:\n  a: {type: Counter, clock: {every: 0}}\n");
  const std::string file = write("child.yaml", "name: child\nextends: broken.yaml\n");
  try {
    fn::load_graph_file(file);
    FAIL() << "a broken base was accepted";
  } catch (const fn::GraphError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u);
    EXPECT_EQ(fs::path(e.diagnostics()[0].where.file).filename(), "broken.yaml");
    EXPECT_EQ(e.diagnostics()[0].where.line, 3);
    EXPECT_EQ(fs::path(e.diagnostics()[1].where.file).filename(), "child.yaml");
    EXPECT_EQ(e.diagnostics()[1].where.line, 2);
    EXPECT_NE(e.diagnostics()[1].message.find("has the problems above"), std::string::npos);
  }
  EXPECT_NE(first_error(write("gone.yaml", "extends: nowhere.yaml\n")).find("nowhere.yaml"), std::string::npos);
}

TEST_F(GraphFolder, GraphsThatExtendEachOtherInALoopAreRefusedNamingTheLoop) {
  write("x.yaml", "extends: y.yaml\n");
  write("y.yaml", "extends: x.yaml\n");
  const std::string err = first_error((dir_ / "x.yaml").string());
  EXPECT_NE(err.find("extend each other in a loop"), std::string::npos) << err;
  EXPECT_EQ(first_error(write("self.yaml", "extends: self.yaml\n")).find("self.yaml:1: extends"), 0u);
  // A chain longer than the limit, without a loop.
  for (int i = 0; i < 10; ++i) write("chain" + std::to_string(i) + ".yaml", "extends: chain" + std::to_string(i + 1) + ".yaml\n");
  write("chain10.yaml", "extends: base.yaml\n");
  EXPECT_NE(first_error((dir_ / "chain0.yaml").string()).find("graphs deep"), std::string::npos);
}

}  // namespace
