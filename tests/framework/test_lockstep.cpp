// Lockstep execution: multi-rate clocks, delays, determinism across threads,
// pipelines and transports, failure isolation, streaming results.
#include <gtest/gtest.h>

#include <set>

#include "feudalnav/framework/executor.hpp"
#include "feudalnav/framework/messages.hpp"
#include "feudalnav/framework/registry.hpp"

namespace {

/// Reports the addresses of the message and the pixel buffer it received.
class FrameAddress : public fn::Actor {
 public:
  fn::Input<fn_Image> frame{this, "frame"};
  void fire(fn::FireContext& ctx) override {
    const auto f = frame.latest();
    ctx.report(name() + ".address", std::to_string(reinterpret_cast<std::uintptr_t>(f.get())));
    ctx.report(name() + ".buffer", std::to_string(reinterpret_cast<std::uintptr_t>(f->data._buffer)));
  }
};
FEUDALNAV_REGISTER_ACTOR(FrameAddress, "FrameAddress", "reports where its frame lives (tests)");

fn::GraphSpec graph(const std::string& yaml) {
  auto g = fn::parse_graph(yaml, "test.yaml");
  fn::validate_graph(g);
  return g;
}

std::vector<fn::EpisodeResult> run(const fn::GraphSpec& g, int threads, int pipelines, int episodes = 6,
                                   bool digest = true) {
  fn::ExecutorOptions o;
  o.threads = threads;
  o.pipelines = pipelines;
  o.digest = digest;
  fn::Executor ex(g, o);
  return ex.run(fn::make_episodes(episodes, 42));
}

const char* kMultiRate = R"(
name: multirate
max_ticks: 7
actors:
  src:  {type: Counter, params: {step: 1}}
  slow: {type: Accumulator, clock: {every: 3}}
  odd:  {type: Accumulator, clock: {every: 2, offset: 1}}
  echo: {type: Accumulator, clock: {on: value}}
connect:
  - src.count -> [slow.value, odd.value]
  - slow.sum -> echo.value
)";

TEST(Lockstep, EveryNFiresOnItsTicksAndSeesEverythingSince) {
  const auto r = run(graph(kMultiRate), 1, 1, 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].ticks, 7u);
  EXPECT_EQ(r[0].end_reason, "max_ticks");
  EXPECT_EQ(r[0].texts.at("slow.fired"), "0,3,6");
  EXPECT_EQ(r[0].texts.at("odd.fired"), "1,3,5");
  // slow at tick 3 has received the counts of ticks 1, 2, 3 (0 was taken at tick 0).
  EXPECT_EQ(r[0].texts.at("slow.seen"), "0,1,2,3,4,5,6");
  EXPECT_DOUBLE_EQ(r[0].numbers.at("slow.sum"), 0 + 1 + 2 + 3 + 4 + 5 + 6);
  // `on:` fires exactly when its input got a message: when slow fired.
  EXPECT_EQ(r[0].texts.at("echo.fired"), "0,3,6");
}

TEST(Lockstep, DelayedFeedbackArrivesOneTickLater) {
  const auto g = graph(R"(
name: loop
max_ticks: 4
actors:
  a: {type: Counter, params: {step: 1}}
  b: {type: Accumulator}
connect:
  - a.count -> b.value
  - {from: b.sum, to: a.feedback, delay: 1}
)");
  const auto r = run(g, 1, 1, 1);
  // a writes tick + 1e-3 * (b's sum as of the previous tick):
  //   tick 0: a = 0,                 sum = 0
  //   tick 1: a = 1 + 1e-3 * 0,      sum = 1
  //   tick 2: a = 2 + 1e-3 * 1,      sum = 3.001
  //   tick 3: a = 3 + 1e-3 * 3.001,  sum = 6.004001
  // Any other delay (0 is a refused cycle, 2 would read sums one tick older) gives another sum.
  EXPECT_NEAR(r[0].numbers.at("b.sum"), 6.004001, 1e-12);
  EXPECT_EQ(r[0].texts.at("b.fired"), "0,1,2,3");
}

const char* kNoisy = R"(
name: noisy
max_ticks: 40
actors:
  src:  {type: Counter, params: {jitter: 5}}
  acc:  {type: Accumulator, clock: {every: 2}}
  src2: {type: Counter, params: {jitter: 1, step: 0.5}}
  acc2: {type: Accumulator, clock: {every: 3}, params: {end_at: 30}}
connect:
  - src.count -> acc.value
  - src2.count -> acc2.value
  - {from: acc.sum, to: src2.feedback, delay: 2}
)";

TEST(Lockstep, BitIdenticalAcrossThreadsAndPipelines) {
  const auto g = graph(kNoisy);
  const auto base = run(g, 1, 1, 8);
  for (auto [n, k] : {std::pair{2, 1}, {1, 4}, {2, 4}, {2, 2}}) {
    const auto other = run(g, n, k, 8);
    ASSERT_EQ(other.size(), base.size());
    for (std::size_t i = 0; i < base.size(); ++i) {
      EXPECT_EQ(other[i].digests, base[i].digests) << "N=" << n << " K=" << k << " episode " << i;
      EXPECT_EQ(other[i].numbers, base[i].numbers);
      EXPECT_EQ(other[i].ticks, base[i].ticks);
    }
  }
  // and the seed matters: episodes differ from one another
  EXPECT_NE(base[0].digests.at("src.count"), base[1].digests.at("src.count"));
  EXPECT_EQ(base[0].end_reason, "end_at");
  EXPECT_EQ(base[0].ticks, 31u);
}

TEST(Lockstep, SameResultsOverDdsAsInProcess) {
  std::string yaml = kNoisy;
  const auto inproc = run(graph(yaml), 2, 2, 4);
  yaml.replace(yaml.find("name: noisy"), 11, "name: noisy_dds\ntransport: dds");
  const auto dds = run(graph(yaml), 2, 2, 4);
  ASSERT_EQ(dds.size(), inproc.size());
  for (std::size_t i = 0; i < dds.size(); ++i) {
    EXPECT_EQ(dds[i].status, "ok") << dds[i].error;
    EXPECT_EQ(dds[i].digests, inproc[i].digests) << "episode " << i;
    EXPECT_EQ(dds[i].numbers, inproc[i].numbers);
  }
}

TEST(Lockstep, AFailingActorFailsOnlyItsEpisode) {
  const auto g = graph(R"(
name: faulty
max_ticks: 10
actors:
  src: {type: Counter}
  bad: {type: Faulty, params: {fail_at: 4, every_nth_episode: 3}}
  acc: {type: Accumulator}
connect:
  - src.count -> [bad.value, acc.value]
)");
  const auto r = run(g, 2, 2, 9);
  ASSERT_EQ(r.size(), 9u);
  for (const auto& e : r) {
    if (e.episode.id % 3 == 0) {
      EXPECT_EQ(e.status, "failed");
      EXPECT_NE(e.error.find("actor 'bad' (Faulty) failed at tick 4: deliberate failure"), std::string::npos) << e.error;
      EXPECT_EQ(e.ticks, 5u);
    } else {
      EXPECT_EQ(e.status, "ok") << e.error;
      EXPECT_EQ(e.ticks, 10u);
    }
  }
}

TEST(Lockstep, ResultsAreDeliveredAsEpisodesComplete) {
  const auto g = graph(kNoisy);
  fn::ExecutorOptions o;
  o.threads = 2;
  o.pipelines = 2;
  fn::Executor ex(g, o);
  std::vector<std::uint64_t> delivered;
  const auto all = ex.run(fn::make_episodes(6, 7), [&](const fn::EpisodeResult& r) { delivered.push_back(r.episode.id); });
  EXPECT_EQ(delivered.size(), 6u);
  EXPECT_EQ(std::set<std::uint64_t>(delivered.begin(), delivered.end()).size(), 6u);
  ASSERT_EQ(all.size(), 6u);
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i].episode.id, i);
}

TEST(Lockstep, FramesAreSharedNotCopied) {
  // Two consumers of one output receive the very same object: FrameAddress
  // reports where its frame lives.
  const auto g = graph(R"(
name: frames
max_ticks: 3
actors:
  cam: {type: FrameSource, params: {width: 64, height: 48}}
  s1: {type: FrameAddress}
  s2: {type: FrameAddress}
connect:
  - cam.frame -> [s1.frame, s2.frame]
)");
  const auto r = run(g, 1, 1, 1);
  EXPECT_EQ(r[0].texts.at("s1.address"), r[0].texts.at("s2.address"));
  EXPECT_EQ(r[0].texts.at("s1.buffer"), r[0].texts.at("s2.buffer"));
}

TEST(Lockstep, ResultJsonIsOneLine) {
  const auto r = run(graph(kMultiRate), 1, 1, 1);
  const std::string j = r[0].to_json();
  EXPECT_EQ(j.find('\n'), std::string::npos);
  EXPECT_NE(j.find("\"slow.fired\":\"0,3,6\""), std::string::npos) << j;
}

}  // namespace
