// Free-running mode and back-pressure: the same actors on wall-clock rates.
#include <gtest/gtest.h>

#include "feudalnav/framework/free_runner.hpp"

namespace {

fn::FreeRunResult run(const std::string& policy, int depth) {
  // A fast camera (200 Hz) into a slow consumer (~20 firings/s: 50 ms of work).
  const std::string yaml = R"(
name: fr
mode: free_running
actors:
  cam:  {type: FrameSource, clock: {hz: 200}, params: {width: 32, height: 24}}
  sink: {type: FrameSink, clock: {hz: 20}, params: {sleep_ms: 1}}
connect:
  - {from: cam.frame, to: sink.frame, depth: )" + std::to_string(depth) + ", policy: " + policy + "}\n";
  auto g = fn::parse_graph(yaml, "fr.yaml");
  fn::Resources res;
  return fn::run_free(g, res, fn::EpisodeInfo{1, 5, "", 0}, std::chrono::milliseconds(600));
}

TEST(FreeRunning, DropOldestKeepsTheWriterAtItsRate) {
  const auto r = run("drop_oldest", 2);
  EXPECT_EQ(r.status, "ok") << r.error;
  EXPECT_EQ(r.end_reason, "duration");
  EXPECT_GT(r.firings.at("cam"), 60u);                  // ~120 expected; generous for a loaded machine
  EXPECT_GT(r.dropped.at("cam.frame->sink.frame"), 20u);  // the slow reader lost the surplus
  EXPECT_LE(r.numbers.at("sink.frames") + r.dropped.at("cam.frame->sink.frame"), double(r.firings.at("cam")));
}

TEST(FreeRunning, BlockSlowsTheWriterToTheReader) {
  const auto r = run("block", 2);
  EXPECT_EQ(r.status, "ok") << r.error;
  EXPECT_EQ(r.dropped.at("cam.frame->sink.frame"), 0u);  // nothing lost
  // The writer could write at most depth + what the reader consumed.
  EXPECT_LE(double(r.firings.at("cam")), r.numbers.at("sink.frames") + 2 + 2);
  EXPECT_LT(r.firings.at("cam"), 40u);  // far below its 200 Hz
}

TEST(FreeRunning, OnClockFiresPerMessageAndActorsCanEndTheRun) {
  auto g = fn::parse_graph(R"(
name: fr2
mode: free_running
actors:
  src: {type: Counter, clock: {hz: 100}}
  acc: {type: Accumulator, clock: {on: value}, params: {end_at: 9}}
connect:
  - {from: src.count, to: acc.value, depth: 64}
)", "fr2.yaml");
  fn::Resources res;
  const auto r = fn::run_free(g, res, fn::EpisodeInfo{1, 5, "", 0}, std::chrono::milliseconds(5000));
  EXPECT_EQ(r.end_reason, "end_at");
  EXPECT_EQ(r.firings.at("acc"), 10u);
  EXPECT_LT(r.wall_seconds, 2.0);
}

}  // namespace
