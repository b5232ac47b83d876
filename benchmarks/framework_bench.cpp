// Framework benchmarks (not tests): in-process hop cost, zero-copy frames,
// DDS frame throughput between two processes, executor scaling and per-firing
// overhead. Figures and the commands that made them: docs/BENCHMARKS.md.
#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <thread>

#include "feudalnav/framework/dds_security.hpp"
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

/// The participant of a benchmark process: plain, or with DDS Security as
/// `identity` of `security_dir` on its own domain (one per protection).
std::unique_ptr<fn::DdsContext> bench_participant(const std::string& security_dir, const std::string& identity,
                                                  int domain) {
  if (security_dir.empty()) return std::make_unique<fn::DdsContext>();
  dds_qos_t* qos = fn::security_qos(security_dir, identity);
  auto dds = std::make_unique<fn::DdsContext>(domain, qos);
  dds_delete_qos(qos);
  return dds;
}

int dds_reader_child(const char* topic, int frames, const std::string& security_dir = "", int domain = 0) {
  auto owned = bench_participant(security_dir, "reader", domain);
  fn::DdsContext& dds = *owned;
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

/// Frames from this process to a child, plain or (with `security_dir`) secured
/// on `domain`. The topic is named as a run's channel w.frame -> r.frame, which
/// the security directory's permissions grant.
void dds_frames(benchmark::State& state, std::uint32_t channels, const std::string& security_dir, int domain) {
  const std::size_t bytes = std::size_t(640) * 480 * channels;
  auto owned = bench_participant(security_dir, "writer", domain);
  fn::DdsContext& dds = *owned;
  int round = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const std::string topic =
        "fn_bench" + std::to_string(getpid()) + "x" + std::to_string(round++) + "_p0_w_frame_to_r_frame";
    const auto w = dds.writer(dds.topic(fn::message_type<fn_Image>(), topic), fn::QosSpec{});
    FILE* child = popen(("'" + self_exe() + "' --dds-reader " + topic + " " + std::to_string(kFrames) +
                         (security_dir.empty() ? "" : " '" + security_dir + "' " + std::to_string(domain)))
                            .c_str(),
                        "r");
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
  state.SetLabel("reliable keep-all, 640x480x" + std::to_string(channels) + " fn::Image (" + std::to_string(bytes) +
                 " B)" + (security_dir.empty() ? "" : ", DDS Security"));
}

void BM_DdsFrameTwoProcesses(benchmark::State& state) {
  // A 640x480 image of state.range(0) bytes per pixel (7 = RGB8 + float depth).
  dds_frames(state, std::uint32_t(state.range(0)), "", 0);
}
BENCHMARK(BM_DdsFrameTwoProcesses)->Arg(1)->Arg(7)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

/// A security directory per data protection (0 none, 1 sign, 2 encrypt), made
/// once per benchmark process for a two-group graph writer -> reader.
std::map<int, std::string>& security_dirs() {
  static std::map<int, std::string> dirs;  // removed by main when the benchmarks are done
  return dirs;
}

std::string security_dir_for(int protection) {
  auto& dirs = security_dirs();
  if (auto it = dirs.find(protection); it != dirs.end()) return it->second;
  const fn::GraphSpec g = fn::parse_graph(R"(
name: bench
actors: {w: {type: FrameSource}, r: {type: FrameSink}}
connect: [w.frame -> r.frame]
deploy: {writer: [w], reader: [r]}
)", "bench.yaml");
  fn::SecurityInit init;
  init.dir = std::filesystem::temp_directory_path() / ("fn_bench_security_" + std::to_string(getpid()) + "_" +
                                                       std::to_string(protection));
  std::filesystem::remove_all(init.dir);
  init.protection = protection == 0 ? fn::DataProtection::None
                    : protection == 1 ? fn::DataProtection::Sign
                                      : fn::DataProtection::Encrypt;
  fn::make_security_dir(g, init);
  return dirs[protection] = init.dir;
}

void BM_DdsFrameTwoProcessesSecure(benchmark::State& state) {
  // 640x480 RGB-D frames with DDS Security; range(0): 0 = data unprotected
  // (authenticated, access-controlled), 1 = signed, 2 = encrypted.
  const int protection = int(state.range(0));
  dds_frames(state, 7, security_dir_for(protection), 11 + protection);
}
BENCHMARK(BM_DdsFrameTwoProcessesSecure)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--dds-reader") return dds_reader_child(argv[2], std::atoi(argv[3]));
  if (argc == 6 && std::string(argv[1]) == "--dds-reader")
    return dds_reader_child(argv[2], std::atoi(argv[3]), argv[4], std::atoi(argv[5]));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (const auto& [protection, dir] : security_dirs()) std::filesystem::remove_all(dir);
  return 0;
}
