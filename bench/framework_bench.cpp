// Framework benchmarks (not tests): in-process hop cost, zero-copy frames,
// DDS frame throughput between two processes, executor scaling and per-firing
// overhead. Figures and the commands that made them: docs/BENCHMARKS.md.
#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "feudalnav/framework/dds_transport.hpp"
#include "feudalnav/framework/executor.hpp"
#include "feudalnav/framework/messages.hpp"

namespace {

// A bare actor owning one output and one input, to time a single hop.
class Hop : public fn::Actor {
 public:
  fn::Output<fn_Image> out{this, "out"};
  fn::Input<fn_Image> in{this, "in"};
  fn::Output<fn_Scalar> sout{this, "sout"};
  fn::Input<fn_Scalar> sin{this, "sin"};
  void fire(fn::FireContext&) override {}
};

void BM_InprocHopSmall(benchmark::State& state) {
  Hop a;
  auto box = std::make_shared<fn::InputMailbox>();
  a.sin.bind(box);
  a.sout.add_sink([box](const std::shared_ptr<const void>& m) { box->push(m); });
  for (auto _ : state) {
    auto m = a.sout.make();
    m->value = 1.0;
    a.sout.write(m);
    a.sin.begin_firing();
    benchmark::DoNotOptimize(a.sin.received());
  }
  state.SetLabel("write + deliver + take of one fn::Scalar (allocation included)");
}
BENCHMARK(BM_InprocHopSmall);

void BM_InprocHopFrame(benchmark::State& state) {
  Hop a;
  auto box = std::make_shared<fn::InputMailbox>();
  a.in.bind(box);
  a.out.add_sink([box](const std::shared_ptr<const void>& m) { box->push(m); });
  // 640x480 RGB-D: RGB8 + float32 depth = 7 bytes a pixel.
  auto frame = fn::make_image(640, 480, 7, 0);
  std::int64_t copies = 0;
  for (auto _ : state) {
    a.out.write(frame);  // the same frame object each time: only the pointer moves
    a.in.begin_firing();
    const auto got = a.in.received();
    if (got.empty() || got.back().get() != frame.get()) ++copies;
  }
  state.counters["copies"] = double(copies);
  state.SetBytesProcessed(state.iterations() * std::int64_t(frame->data._length));
  state.SetLabel("640x480 RGB-D (2.15 MB) hop; copies must be 0");
}
BENCHMARK(BM_InprocHopFrame);

fn::GraphSpec graph(const std::string& yaml) {
  auto g = fn::parse_graph(yaml, "bench.yaml");
  fn::validate_graph(g);
  return g;
}

void BM_LockstepFiring(benchmark::State& state) {
  // A chain of trivial actors: the time per firing is the scheduler's overhead
  // plus one message allocation and hop.
  const auto g = graph(R"(
name: overhead
max_ticks: 20000
actors:
  a: {type: Counter}
  b: {type: Counter}
  c: {type: Counter}
  d: {type: Counter, clock: {every: 2}}
connect:
  - a.count -> b.feedback
  - b.count -> c.feedback
  - c.count -> d.feedback
)");
  fn::ExecutorOptions o;
  o.threads = 1;
  o.pipelines = 1;
  fn::Executor ex(g, o);
  double firings = 0, seconds = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    auto r = ex.run(fn::make_episodes(1, 1));
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    firings += double(r[0].ticks) * 3.5;
  }
  state.counters["ns_per_firing"] = 1e9 * seconds / firings;
  state.SetLabel("trivial actors: scheduling + one Scalar written per firing");
}
BENCHMARK(BM_LockstepFiring)->Unit(benchmark::kMillisecond);

void BM_ExecutorScaling(benchmark::State& state) {
  // CPU-bound, independent pipelines: 8 episodes of busy actors.
  const auto g = graph(R"(
name: scaling
max_ticks: 40
actors:
  a: {type: Counter}
  b: {type: Accumulator, params: {spin: 200000}}
connect:
  - a.count -> b.value
)");
  fn::ExecutorOptions o;
  o.threads = int(state.range(0));
  o.pipelines = int(state.range(0));
  fn::Executor ex(g, o);
  for (auto _ : state) benchmark::DoNotOptimize(ex.run(fn::make_episodes(16, 3)));
  state.SetLabel(std::to_string(state.range(0)) + " threads / pipelines, 16 CPU-bound episodes");
}
BENCHMARK(BM_ExecutorScaling)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// DDS: this process writes 640x480 RGB-D frames, a child process (this
// binary, re-executed: forking a process with DDS threads is unsafe) reads them.
constexpr int kFrames = 1500;

int dds_reader_child(const char* topic, int frames) {
  fn::DdsContext dds;
  const auto& type = fn::message_type<fn_Image>();
  const auto r = dds.reader(dds.topic(type, topic), fn::QosSpec{});
  std::printf("ready\n");
  std::fflush(stdout);
  // Woken by a waitset on data, like ddsperf's subscriber, not by polling.
  const dds_entity_t ws = dds_create_waitset(dds.participant());
  const dds_entity_t rc = dds_create_readcondition(r, DDS_ANY_STATE);
  dds_waitset_attach(ws, rc, 0);
  int got = 0;
  while (got < frames) {
    for (auto& s : fn::take_all(r, type)) {
      if (!s.valid) {
        std::fprintf(stderr, "reader: rejected sample: %s\n", s.why.c_str());
        return 1;
      }
      ++got;
    }
    if (got < frames) dds_waitset_wait(ws, nullptr, 0, DDS_MSECS(100));
  }
  std::printf("done\n");
  std::fflush(stdout);
  return 0;
}

std::string self_exe() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  return std::string(buf, n > 0 ? std::size_t(n) : 0);
}

void BM_DdsFrameTwoProcesses(benchmark::State& state) {
  // A 640x480 image of state.range(0) bytes per pixel (7 = RGB8 + float depth).
  const std::uint32_t channels = std::uint32_t(state.range(0));
  const std::size_t bytes = std::size_t(640) * 480 * channels;
  fn::DdsContext dds;
  int round = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const std::string topic = "fn_bench_frames_" + std::to_string(getpid()) + "_" + std::to_string(round++);
    const auto w = dds.writer(dds.topic(fn::message_type<fn_Image>(), topic), fn::QosSpec{});
    FILE* child = popen(("'" + self_exe() + "' --dds-reader " + topic + " " + std::to_string(kFrames)).c_str(), "r");
    char line[64];
    if (!child || !std::fgets(line, sizeof line, child)) state.SkipWithError("reader process failed");
    for (;;) {
      dds_publication_matched_status_t st;
      if (dds_get_publication_matched_status(w, &st) == DDS_RETCODE_OK && st.current_count > 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    auto frame = fn::make_image(640, 480, channels, 0);
    state.ResumeTiming();
    for (int i = 0; i < kFrames; ++i) {
      frame->stamp.tick = std::uint32_t(i);
      while (dds_write(w, frame.get()) == DDS_RETCODE_TIMEOUT) {
      }
    }
    if (!std::fgets(line, sizeof line, child)) state.SkipWithError("reader process failed");
    state.PauseTiming();
    pclose(child);
    dds_delete(w);
    state.ResumeTiming();
  }
  state.counters["frames_per_s"] = benchmark::Counter(double(kFrames) * double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetBytesProcessed(std::int64_t(kFrames) * std::int64_t(bytes) * state.iterations());
  state.SetLabel("reliable keep-all, 640x480x" + std::to_string(channels) + " fn::Image (" + std::to_string(bytes) + " B)");
}
BENCHMARK(BM_DdsFrameTwoProcesses)->Arg(1)->Arg(7)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--dds-reader") return dds_reader_child(argv[2], std::atoi(argv[3]));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
