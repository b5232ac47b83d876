// Malformed graphs: each must be refused before anything runs, with a message
// that names the place in the file and the problem.
#include <gtest/gtest.h>

#include "feudalnav/framework/graph.hpp"

namespace {

struct BadGraph {
  const char* name;
  const char* yaml;
  const char* expected;  // substring of the diagnostic
  int line;              // expected line of the first diagnostic (0: do not check)
};

std::string first_error(const std::string& yaml, int* line = nullptr) {
  try {
    fn::GraphSpec g = fn::parse_graph(yaml, "bad.yaml");
    fn::validate_graph(g);
  } catch (const fn::GraphError& e) {
    if (line) *line = e.diagnostics().front().where.line;
    return e.what();
  }
  return "";
}

const BadGraph kBad[] = {
    {"yaml_syntax", "name: x\nactors: {a: {type: Counter}\n", "YAML syntax", 0},
    {"not_a_map", "- a\n- b\n", "must be a YAML map", 1},
    {"no_actors", "name: x\n", "has no actors", 0},
    {"unknown_top_key", "name: x\nactorz: {}\nactors: {a: {type: Counter}}\n", "unknown key 'actorz'", 2},
    {"unknown_type", "actors:\n  a: {type: Countr}\n", "did you mean 'Counter'", 2},
    {"missing_type", "actors:\n  a: {params: {start: 1}}\n", "has no type", 2},
    {"duplicate_actor", "actors:\n  a: {type: Counter}\n  a: {type: Counter}\n", "duplicate actor name 'a'", 3},
    {"unknown_param", "actors:\n  a: {type: Counter, params: {stepp: 2}}\n", "has no parameter 'stepp'", 2},
    {"bad_param_type", "actors:\n  a: {type: Counter, params: {step: fast}}\n", "expected a number", 2},
    {"param_out_of_range", "actors:\n  a: {type: Counter, params: {jitter: -1}}\n", "outside [0, 1e+06]", 2},
    {"missing_required_param", "actors:\n  m: {type: NeedsModel}\n", "needs parameter 'model'", 2},
    {"word_param_not_one_of", "actors:\n  m: {type: NeedsModel, params: {model: a.pt, mode: quick}}\n",
     "'quick' is not one of: fast, exact", 2},
    {"list_param_not_list", "actors:\n  m: {type: NeedsModel, params: {model: a.pt, size: 3}}\n", "expected a list<double>", 2},
    {"unknown_port", "actors:\n  a: {type: Counter}\n  b: {type: Accumulator}\nconnect:\n  - a.cnt -> b.value\n",
     "has no output 'cnt'", 5},
    {"input_used_as_output",
     "actors:\n  a: {type: Counter}\n  b: {type: Accumulator}\nconnect:\n  - b.value -> a.feedback\n  - a.count -> b.value\n",
     "'value' is an input", 5},
    {"type_mismatch", "actors:\n  f: {type: FrameSource}\n  b: {type: Accumulator}\nconnect:\n  - f.frame -> b.value\n",
     "type mismatch: f.frame writes fn::Image but b.value reads fn::Scalar", 5},
    {"unconnected_required_input", "actors:\n  b: {type: Accumulator}\n", "required input b.value", 2},
    {"input_fed_twice",
     "actors:\n  a: {type: Counter}\n  c: {type: Counter}\n  b: {type: Accumulator}\nconnect:\n  - a.count -> b.value\n  - c.count -> b.value\n",
     "already fed by a.count", 7},
    {"cycle_without_delay",
     "actors:\n  a: {type: Counter}\n  b: {type: Accumulator}\nconnect:\n  - a.count -> b.value\n  - b.sum -> a.feedback\n",
     "cycle with no delay", 0},
    {"arrow_missing", "actors:\n  a: {type: Counter}\nconnect:\n  - a.count b.value\n", "has no '->'", 4},
    {"bad_port_ref", "actors:\n  a: {type: Counter}\nconnect:\n  - a -> b.value\n", "is not a port reference", 4},
    {"port_ref_with_space", "actors:\n  a: {type: Counter}\nconnect:\n  - a.co unt -> b.value\n", "is not a port reference", 4},
    {"port_ref_leading_digit", "actors:\n  a: {type: Counter}\nconnect:\n  - a.count -> 9b.value\n", "is not a port reference", 4},
    {"unknown_actor_in_connection", "actors:\n  a: {type: Counter}\nconnect:\n  - a.count -> z.value\n",
     "unknown actor 'z'", 4},
    {"bad_clock", "actors:\n  a: {type: Counter, clock: {every: 0}}\n", "clock.every must be >= 1", 2},
    {"clock_rate_absurd", "mode: free_running\nactors:\n  a: {type: Counter, clock: {hz: 1e-300}}\n",
     "clock.hz must be in [0.001, 10000], got 1e-300", 3},
    {"two_documents", "actors:\n  a: {type: Counter}\n---\nactors:\n  b: {type: Counter}\n",
     "holds one YAML document, this one has more", 3},
    // yaml-cpp's LoadAll loops for ever (growing memory) on a stream that starts with ',' (found by fuzz_graph).
    {"leading_comma", " , clock: {every: 1}}\n", "must be a YAML map", 1},
    {"second_document_of_a_comma", "actors:\n  a: {type: Counter}\n---\n,\n", "holds one YAML document", 3},
    {"clock_on_unknown_input",
     "actors:\n  a: {type: Counter}\n  b: {type: Accumulator, clock: {on: valu}}\nconnect:\n  - a.count -> b.value\n",
     "no such input", 3},
    {"unknown_deploy_actor", "actors:\n  a: {type: Counter}\ndeploy:\n  left: [a, ghost]\n", "unknown actor 'ghost'", 4},
    {"actor_in_two_groups", "actors:\n  a: {type: Counter}\ndeploy:\n  left: [a]\n  right: [a]\n",
     "in deploy groups 'left' and 'right'", 4},
    {"privileged_to_agent", "actors:\n  o: {type: Oracle}\n  p: {type: AgentProbe}\nconnect:\n  - o.truth -> p.value\n",
     "agent actor 'p' reads privileged channel o.truth", 5},
    {"privileged_to_marked_agent",
     "actors:\n  o: {type: Oracle}\n  b: {type: Accumulator, agent: true}\nconnect:\n  - o.truth -> b.value\n",
     "reads privileged channel", 5},
    // Ground truth laundered through a non-agent actor is still ground truth.
    {"privileged_through_a_non_agent",
     "actors:\n  o: {type: Oracle}\n  acc: {type: Accumulator}\n  p: {type: AgentProbe}\nconnect:\n  - o.truth -> acc.value\n"
     "  - acc.sum -> p.value\n",
     "agent actor 'p' reads acc.sum, computed from privileged channel o.truth (through acc)", 7},
    {"agent_false_on_an_agent_type", "actors:\n  p: {type: AgentProbe, agent: false}\n",
     "`agent: false` cannot switch off its ground-truth audit", 2},
    {"bad_transport", "actors:\n  a: {type: Counter}\ntransport: carrier_pigeon\n", "unknown transport", 3},
    {"block_in_lockstep",
     "actors:\n  a: {type: Counter}\n  b: {type: Accumulator}\nconnect:\n  - {from: a.count, to: b.value, policy: block}\n",
     "policy: block is for free-running", 5},
    {"best_effort_lockstep_dds",
     "actors:\n  a: {type: Counter}\n  b: {type: Accumulator}\nconnect:\n  - {from: a.count, to: b.value, transport: dds, qos: {reliability: best_effort}}\n",
     "must be reliable", 5},
    {"hz_in_lockstep", "actors:\n  a: {type: Counter, clock: {hz: 10}}\n", "only a free-running graph uses", 2},
    {"every_in_free_running", "mode: free_running\nactors:\n  a: {type: Counter, clock: {hz: 10, every: 5, offset: 2}}\n",
     "count the ticks of a lockstep graph", 3},
    {"free_running_without_rate", "mode: free_running\nactors:\n  a: {type: Counter}\n", "no rate for free-running", 3},
    {"negative_delay",
     "actors:\n  a: {type: Counter}\n  b: {type: Accumulator}\nconnect:\n  - {from: a.count, to: b.value, delay: -1}\n",
     "delay must be >= 0", 5},
};

class MalformedGraph : public ::testing::TestWithParam<BadGraph> {};

TEST_P(MalformedGraph, IsRefusedWithItsMessage) {
  const BadGraph& b = GetParam();
  int line = -1;
  const std::string error = first_error(b.yaml, &line);
  ASSERT_FALSE(error.empty()) << "graph was accepted:\n" << b.yaml;
  EXPECT_NE(error.find(b.expected), std::string::npos) << "got: " << error;
  EXPECT_NE(error.find("bad.yaml"), std::string::npos) << "no file name in: " << error;
  if (b.line > 0) {
    EXPECT_EQ(line, b.line) << error;
  }
}

INSTANTIATE_TEST_SUITE_P(Graphs, MalformedGraph, ::testing::ValuesIn(kBad),
                         [](const auto& info) { return std::string(info.param.name); });

// libstdc++'s std::regex recursed once per character: a 70k-character line took the stack (a segfault).
TEST(GraphValidation, HugeConnectionTextIsRefusedNotACrash) {
  const std::string base = "actors:\n  a: {type: Counter}\n  b: {type: Accumulator}\nconnect:\n  - ";
  const std::string no_arrow = first_error(base + std::string(70000, 'x') + "\n");
  EXPECT_NE(no_arrow.find("has no '->'"), std::string::npos) << no_arrow.substr(0, 300);
  EXPECT_NE(no_arrow.find("(70000 characters)"), std::string::npos) << "the message quotes the text cut short";
  EXPECT_LT(no_arrow.size(), 1000u);
  const std::string long_port = first_error(base + "a.count -> b." + std::string(40000, 'v') + "\n");
  EXPECT_NE(long_port.find("is not a port reference"), std::string::npos) << long_port.substr(0, 300);
  EXPECT_NE(long_port.find("at most 128 characters"), std::string::npos);
  const std::string spaced = first_error(base + "a.count   ->   b.value   \n");
  EXPECT_EQ(spaced, "") << "spaces around the arrow and the end are fine";
}

// A 10 MB graph of 250k actors took 6-20 s to load with no limit.
TEST(GraphValidation, GraphsBeyondTheSizeLimitsAreRefusedNamingTheLimit) {
  std::string many = "actors:\n";
  for (int k = 0; k < 5000; ++k) many += "  a" + std::to_string(k) + ": {type: Counter}\n";
  EXPECT_NE(first_error(many).find("declares 5000 actors, more than 4096"), std::string::npos) << first_error(many);
  std::string wide = "actors:\n  a: {type: Counter}\n  b: {type: Accumulator}\nconnect:\n  - a.count -> [";
  for (int k = 0; k < 17000; ++k) wide += std::string(k ? ", " : "") + "b.value";
  wide += "]\n";
  EXPECT_NE(first_error(wide).find("declares 17000 connections, more than 16384"), std::string::npos);
  const std::string big = "name: big\n# " + std::string(std::size_t(1) << 20, 'x') + "\n";
  EXPECT_NE(first_error(big).find("larger than a graph file may be (1 MiB)"), std::string::npos);
}

TEST(GraphValidation, ADeviceOrADirectoryIsNotAGraphFile) {
  for (const std::string& p : {std::string("/dev/zero"), ::testing::TempDir()}) {
    try {
      fn::load_graph_file(p);
      FAIL() << p << " was read as a graph";
    } catch (const fn::GraphError& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
  }
}

TEST(GraphValidation, ErrorsCarryAFix) {
  const std::string e = first_error("actors:\n  a: {type: Counter}\n  b: {type: Accumulator}\nconnect:\n  - a.count -> b.value\n  - b.sum -> a.feedback\n");
  EXPECT_NE(e.find("fix: add `delay: 1`"), std::string::npos) << e;
}

TEST(GraphValidation, ReportsEveryProblemAtOnce) {
  try {
    fn::validate_graph(fn::parse_graph("actors:\n  a: {type: Countr}\n  b: {type: Accumulator, params: {nope: 1}}\n", "bad.yaml"));
    FAIL() << "accepted";
  } catch (const fn::GraphError& e) {
    EXPECT_GE(e.diagnostics().size(), 3u) << e.what();  // unknown type, unknown param, unconnected input
  }
}

TEST(GraphValidation, AnInputFedByAMistypedActorIsNotAlsoReportedUnconnected) {
  try {
    fn::validate_graph(fn::parse_graph("actors:\n  a: {type: Countr}\n  b: {type: Accumulator}\nconnect:\n  - a.count -> b.value\n",
                                       "bad.yaml"));
    FAIL() << "accepted";
  } catch (const fn::GraphError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_NE(e.diagnostics()[0].message.find("unknown actor type 'Countr'"), std::string::npos) << e.what();
  }
}

TEST(GraphValidation, InvisibleAndReorderingCharactersInAGraphAreEscapedInItsErrors) {
  // A right-to-left override (U+202E) in a type and a zero-width space (U+200B) in a parameter
  // name would make the terminal show another text than the file holds.
  try {
    fn::validate_graph(fn::parse_graph("actors:\n  a: {type: Coun\xe2\x80\xaeter}\n"
                                       "  b: {type: Accumulator, params: {no\xe2\x80\x8bpe: 1}}\n",
                                       "bidi.yaml"));
    FAIL() << "accepted";
  } catch (const fn::GraphError& e) {
    const std::string shown = e.what();
    EXPECT_EQ(shown.find("\xe2\x80\xae"), std::string::npos) << "raw override in: " << shown;
    EXPECT_EQ(shown.find("\xe2\x80\x8b"), std::string::npos) << "raw zero-width space in: " << shown;
    EXPECT_NE(shown.find("Coun\\xe2\\x80\\xaeter"), std::string::npos) << shown;
    EXPECT_NE(shown.find("no\\xe2\\x80\\x8bpe"), std::string::npos) << shown;
    EXPECT_NE(e.diagnostics()[0].str().find("bidi.yaml:2:"), std::string::npos) << shown;
  }
}

TEST(GraphValidation, AValidGraphPassesAndHasAnOrder) {
  const auto g = fn::parse_graph(
      "actors:\n  b: {type: Accumulator}\n  a: {type: Counter}\nconnect:\n  - a.count -> b.value\n  - {from: b.sum, to: a.feedback, delay: 1}\n",
      "good.yaml");
  EXPECT_NO_THROW(fn::validate_graph(g));
  const auto order = fn::firing_order(g);
  ASSERT_EQ(order.size(), 2u);
  EXPECT_EQ(g.actors[order[0]].name, "a");  // producer before consumer despite declaration order
}

TEST(GraphValidation, MissingFileIsNamed) {
  try {
    fn::load_graph_file("/nonexistent/graph.yaml");
    FAIL();
  } catch (const fn::GraphError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/graph.yaml"), std::string::npos);
  }
}

TEST(GraphValidation, DotListsActorsAndGroups) {
  const auto g = fn::parse_graph(
      "name: d\nactors:\n  a: {type: Counter}\n  b: {type: Accumulator}\nconnect:\n  - a.count -> b.value\ndeploy: {left: [a], right: [b]}\n",
      "d.yaml");
  const std::string dot = fn::to_dot(g);
  EXPECT_NE(dot.find("cluster_left"), std::string::npos);
  EXPECT_NE(dot.find("\"a\" -> \"b\""), std::string::npos);
  EXPECT_NE(dot.find("style=dashed"), std::string::npos);  // crosses groups: DDS
}

}  // namespace
