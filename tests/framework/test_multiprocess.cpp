// One graph deployed over processes: the same results as in one process, in
// two processes on this machine, and in two network namespaces joined by a
// veth pair (two "hosts"); a peer that dies is reported within 5 s; an outside
// writer's duplicates fail their episodes and its flood is dropped and counted.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <thread>

#include "feudalnav/framework/dds_transport.hpp"
#include "feudalnav/framework/executor.hpp"
#include "feudalnav/framework/messages.hpp"

namespace {

const char* kGraph = R"(
name: split
max_ticks: 30
actors:
  camera:   {type: FrameSource, params: {width: 320, height: 240, channels: 4, end_at: 20}}
  counter:  {type: Counter, params: {jitter: 1}}
  consumer: {type: FrameSink}
  sum:      {type: Accumulator, clock: {every: 3}}
connect:
  - camera.frame -> consumer.frame
  - counter.count -> sum.value
  - {from: sum.sum, to: counter.feedback, delay: 1}
deploy:
  left: [camera, counter]
  right: [consumer, sum]
)";

std::string self_exe() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  return std::string(buf, n > 0 ? std::size_t(n) : 0);
}

std::string write_graph(const std::string& tag, const std::string& yaml) {
  const std::string path = ::testing::TempDir() + "/mp_" + tag + "_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << yaml;
  return path;
}

// (episode, channel) -> digest, and (episode, number) -> value, from JSON lines.
using Fingerprint = std::map<std::string, std::string>;

void add_lines(Fingerprint& fp, const std::string& jsonl) {
  std::istringstream in(jsonl);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] != '{') continue;
    const auto ep = line.substr(0, line.find(','));
    for (const char* section : {"\"digests\":{", "\"numbers\":{"}) {
      auto b = line.find(section);
      if (b == std::string::npos) continue;
      b += std::strlen(section);
      const auto e = line.find('}', b);
      std::istringstream items(line.substr(b, e - b));
      for (std::string item; std::getline(items, item, ',');) fp[ep + " " + item.substr(0, item.find(':'))] = item;
    }
    if (line.find("\"status\":\"ok\"") == std::string::npos) fp[ep + " status"] = "not ok: " + line;
  }
}

Fingerprint in_process(const std::string& yaml) {
  auto g = fn::parse_graph(yaml, "split.yaml");
  fn::ExecutorOptions o;
  o.digest = true;
  o.threads = 2;
  fn::Executor ex(g, o);
  Fingerprint fp;
  std::string lines;
  for (const auto& r : ex.run(fn::make_episodes(4, 99))) lines += r.to_json() + "\n";
  add_lines(fp, lines);
  return fp;
}

struct Child {
  FILE* pipe;
  std::string output;
  int status;
};

FILE* start(const std::string& prefix, const std::string& graph, const std::string& group, const std::string& run_id,
            int episodes, int peer_timeout_ms = 20000) {
  const std::string cmd = prefix + "'" + self_exe() + "' --group-runner '" + graph + "' " + group + " " + run_id + " " +
                          std::to_string(episodes) + " 99 " + std::to_string(peer_timeout_ms) + " 2>&1";
  return popen(cmd.c_str(), "r");
}

std::string finish(FILE* p, int* status) {
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  *status = pclose(p);
  return out;
}

Fingerprint two_processes(const std::string& graph, const std::string& run_id, const std::string& prefix_left = "",
                          const std::string& prefix_right = "") {
  FILE* left = start(prefix_left, graph, "left", run_id, 4);
  FILE* right = start(prefix_right, graph, "right", run_id, 4);
  int sl = 0, sr = 0;
  const std::string out_l = finish(left, &sl), out_r = finish(right, &sr);
  EXPECT_EQ(sl, 0) << out_l;
  EXPECT_EQ(sr, 0) << out_r;
  Fingerprint fp;
  add_lines(fp, out_l);
  add_lines(fp, out_r);
  return fp;
}

TEST(MultiProcess, TwoProcessesGiveBitIdenticalResults) {
  const auto reference = in_process(kGraph);
  ASSERT_GE(reference.size(), 4u * 3u);
  const std::string graph = write_graph("local", kGraph);
  const auto split = two_processes(graph, "mp_local_" + std::to_string(getpid()));
  EXPECT_EQ(split, reference);
}

bool run_ok(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()) == 0; }

TEST(MultiProcess, TwoNetworkNamespacesOverVethGiveBitIdenticalResults) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to create network namespaces (ip netns); skipped";
  if (!run_ok("command -v ip")) GTEST_SKIP() << "iproute2 (`ip`) is not installed; skipped";
  const std::string a = "fnA" + std::to_string(getpid() % 100000), b = "fnB" + std::to_string(getpid() % 100000);
  const std::string va = "va" + std::to_string(getpid() % 100000), vb = "vb" + std::to_string(getpid() % 100000);
  auto cleanup = [&] {
    run_ok("ip netns del " + a);
    run_ok("ip netns del " + b);
  };
  cleanup();
  // Two "hosts" with their own addresses, joined by a veth pair: the only way
  // between the two processes is the (virtual) network.
  ASSERT_TRUE(run_ok("ip netns add " + a) && run_ok("ip netns add " + b) &&
              run_ok("ip link add " + va + " type veth peer name " + vb) && run_ok("ip link set " + va + " netns " + a) &&
              run_ok("ip link set " + vb + " netns " + b) &&
              run_ok("ip -n " + a + " addr add 10.77.0.1/24 dev " + va) &&
              run_ok("ip -n " + b + " addr add 10.77.0.2/24 dev " + vb) && run_ok("ip -n " + a + " link set " + va + " up") &&
              run_ok("ip -n " + b + " link set " + vb + " up") && run_ok("ip -n " + a + " link set lo up") &&
              run_ok("ip -n " + b + " link set lo up"))
      << "could not set up network namespaces";
  const auto reference = in_process(kGraph);
  const std::string graph = write_graph("netns", kGraph);
  const std::string run_id = "mp_netns_" + std::to_string(getpid());
  const auto split = two_processes(graph, run_id, "ip netns exec " + a + " ", "ip netns exec " + b + " ");
  cleanup();
  EXPECT_EQ(split, reference);
}

TEST(MultiProcess, ADeadPeerIsReportedWithinFiveSeconds) {
  std::string yaml = kGraph;
  yaml.replace(yaml.find("max_ticks: 30"), 13, "max_ticks: 100000");
  yaml.replace(yaml.find("end_at: 20"), 10, "end_at: -1");
  const std::string graph = write_graph("dead", yaml);
  const std::string run_id = "mp_dead_" + std::to_string(getpid());
  // The left group runs in a child we can kill; the right one in another child we watch.
  const pid_t left = fork();
  if (left == 0) {
    execl(self_exe().c_str(), self_exe().c_str(), "--group-runner", graph.c_str(), "left", run_id.c_str(), "1000", "99",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  FILE* right = start("", graph, "right", run_id, 1000);
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // well under way
  kill(left, SIGKILL);
  waitpid(left, nullptr, 0);
  const auto killed_at = std::chrono::steady_clock::now();
  int status = 0;
  const std::string out = finish(right, &status);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("peer group 'left'"), std::string::npos) << out.substr(out.size() > 2000 ? out.size() - 2000 : 0);
  EXPECT_LT(seconds, 5.0);
}

}  // namespace

// --- An outside participant on a run's topics (issue "Multi-process runs") ---

namespace intruder {

/// Writes well-formed frames on the camera -> consumer channel of pipeline `p`
/// of run `run_id`, stamped (episode, tick) by `stamp(k)` for k < count, once
/// the run's reader is there and its episodes have begun.
void write_frames(const std::string& run_id, int p, int count,
                  const std::function<std::pair<std::uint64_t, std::uint32_t>(int)>& stamp) {
  fn::DdsContext dds;
  const std::string topic = "fn_" + fn::topic_safe(run_id) + "_p" + std::to_string(p) + "_" +
                            fn::topic_safe("camera_frame_to_consumer_frame");
  const dds_entity_t w = dds.writer(dds.topic(fn::message_type<fn_Image>(), topic), fn::QosSpec{});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  dds_publication_matched_status_t st{};
  while ((dds_get_publication_matched_status(w, &st) != DDS_RETCODE_OK || st.current_count == 0) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_GT(st.current_count, 0u) << "the run's reader on " << topic << " never appeared";
  // Write once the run is in its episodes (its first lockstep record), as an
  // intruder on a running deployment would.
  const dds_entity_t control = dds.reader(
      dds.topic(fn::message_type<fn_ActorDone>(), "fn_" + fn::topic_safe(run_id) + "_p" + std::to_string(p) + "_control"),
      fn::QosSpec{});
  bool running = false;
  while (!running && std::chrono::steady_clock::now() < deadline) {
    running = !fn::take_all(control, fn::message_type<fn_ActorDone>()).empty();
    if (!running) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  dds_delete(control);
  ASSERT_TRUE(running) << "the run never started its episodes";
  auto img = fn::make_image(320, 240, 4, 0);
  for (int k = 0; k < count; ++k) {
    std::tie(img->stamp.episode, img->stamp.tick) = stamp(k);
    img->data._buffer[0] = 0xEE;  // a checksum no genuine frame gives
    dds_return_t rc;
    while ((rc = dds_write(w, img.get())) == DDS_RETCODE_TIMEOUT && std::chrono::steady_clock::now() < deadline) {
    }  // the run's reader queue is full (64 samples): it takes them as it goes
    ASSERT_EQ(rc, DDS_RETCODE_OK);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let reliable delivery finish
  dds_delete(w);
}

}  // namespace intruder

// A second sample for an (episode, tick) that a run already has, or gets later,
// fails that episode with a clear error; no episode reports `ok` with another
// writer's data in it.
TEST(MultiProcess, ADuplicateSampleFailsItsEpisodeNotSilently) {
  std::string yaml = kGraph;
  yaml.replace(yaml.find("end_at: 20"), 10, "end_at: 25");
  yaml.replace(yaml.find("max_ticks: 30"), 13, "max_ticks: 40");
  const auto reference = in_process(yaml);
  const std::string graph = write_graph("dup", yaml);
  const std::string run_id = "mp_dup_" + std::to_string(getpid());
  FILE* left = start("", graph, "left", run_id, 4);
  FILE* right = start("", graph, "right", run_id, 4);
  // Every tick of the first two episodes of each pipeline (0, 2 on p0; 1, 3 on p1).
  std::thread t0([&] { intruder::write_frames(run_id, 0, 52, [](int k) { return std::pair{std::uint64_t(k / 26 * 2), std::uint32_t(k % 26)}; }); });
  intruder::write_frames(run_id, 1, 52, [](int k) { return std::pair{std::uint64_t(k / 26 * 2 + 1), std::uint32_t(k % 26)}; });
  t0.join();
  int sl = 0, sr = 0;
  const std::string out_l = finish(left, &sl), out_r = finish(right, &sr);
  int failed_by_duplicate = 0;
  std::istringstream lines(out_r);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("{\"episode\":", 0) != 0) continue;
    if (line.find("\"status\":\"ok\"") != std::string::npos) {
      // An ok episode must be the genuine one, channel digests and numbers alike.
      Fingerprint fp;
      add_lines(fp, line);
      for (const auto& [key, value] : fp) EXPECT_EQ(reference.at(key), value) << line;
    } else {
      EXPECT_NE(line.find("a second sample for episode"), std::string::npos) << line;
      ++failed_by_duplicate;
    }
  }
  EXPECT_GT(failed_by_duplicate, 0) << out_r;
}

// Frames stamped for an episode no pipeline runs, or ticks far ahead, are
// dropped on arrival and counted: the run's results are untouched and the
// consumer's peak memory stays within 40 MB of a run without the flood (600
// frames of 300 KB, 184 MB: kept, they would add more than that).
TEST(MultiProcess, AFloodForEpisodesNoPipelineRunsIsDroppedAndCounted) {
  std::string yaml = kGraph;
  yaml.replace(yaml.find("end_at: 20"), 10, "end_at: 60");
  yaml.replace(yaml.find("max_ticks: 30"), 13, "max_ticks: 80");
  const auto reference = in_process(yaml);
  const std::string graph = write_graph("flood", yaml);
  const std::string run_id = "mp_flood_" + std::to_string(getpid());
  FILE* left = start("", graph, "left", run_id, 4);
  FILE* right = start("", graph, "right", run_id, 4);
  std::thread t0([&] { intruder::write_frames(run_id, 0, 300, [](int k) { return std::pair{std::uint64_t(1e12) + k, 0u}; }); });
  intruder::write_frames(run_id, 1, 300, [](int k) { return std::pair{std::uint64_t(1), std::uint32_t(1000 + k)}; });
  t0.join();
  int sl = 0, sr = 0;
  const std::string out_l = finish(left, &sl), out_r = finish(right, &sr);
  EXPECT_EQ(sl, 0) << out_l.substr(out_l.size() > 1500 ? out_l.size() - 1500 : 0);
  EXPECT_EQ(sr, 0) << out_r.substr(out_r.size() > 1500 ? out_r.size() - 1500 : 0);
  Fingerprint fp;
  add_lines(fp, out_l);
  add_lines(fp, out_r);
  EXPECT_EQ(fp, reference);
  // The same run without the flood: the consumer's peak memory.
  FILE* left2 = start("", graph, "left", run_id + "_quiet", 4);
  FILE* right2 = start("", graph, "right", run_id + "_quiet", 4);
  int s2l = 0, s2r = 0;
  finish(left2, &s2l);
  const std::string quiet_r = finish(right2, &s2r);
  auto peak_kb = [](const std::string& out) {
    const auto p = out.find("peak_rss_kb ");
    return p == std::string::npos ? -1L : std::stol(out.substr(p + 12));
  };
  ASSERT_GT(peak_kb(quiet_r), 0) << quiet_r;
  // Measured here: 3-6 MB above the quiet run (a channel's reader holds at most 64 samples, 20 MB).
  EXPECT_LT(peak_kb(out_r), peak_kb(quiet_r) + 40 * 1024) << "the flood is 184 MB; it must not be kept";
  const auto at = out_r.find("ignored camera.frame -> consumer.frame ");
  ASSERT_NE(at, std::string::npos) << out_r;
  // Those that arrive after the last episode stay in the reader, uncounted.
  const unsigned long ignored = std::stoul(out_r.substr(at + std::strlen("ignored camera.frame -> consumer.frame ")));
  EXPECT_GE(ignored, 300u) << out_r;
  EXPECT_LE(ignored, 600u) << out_r;
  std::printf("consumer peak memory: %.1f MB without the flood, %.1f MB with it; %lu frames dropped and counted\n",
              peak_kb(quiet_r) / 1024.0, peak_kb(out_r) / 1024.0, ignored);
}

// A reliable outside reader that never takes its samples stalls the channel's
// writer: the run fails once its writes have been blocked for the peer timeout
// (4 s here), naming the topic, instead of stalling or crawling for ever.
TEST(MultiProcess, AReaderThatNeverTakesFailsTheRunNamingTheTopic) {
  std::string yaml = kGraph;
  yaml.replace(yaml.find("max_ticks: 30"), 13, "max_ticks: 3000");  // the run takes 12 s when nothing stalls
  yaml.replace(yaml.find("end_at: 20"), 10, "end_at: -1");
  const std::string graph = write_graph("stall", yaml);
  const std::string run_id = "mp_stall_" + std::to_string(getpid());
  fn::DdsContext dds;
  const std::string topic = "fn_" + fn::topic_safe(run_id) + "_p0_" + fn::topic_safe("camera_frame_to_consumer_frame");
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_resource_limits(q, 2, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);  // full after two frames
  const dds_entity_t stuck = dds_create_reader(dds.participant(), dds.topic(fn::message_type<fn_Image>(), topic), q, nullptr);
  dds_delete_qos(q);
  ASSERT_GT(stuck, 0);
  const auto t0 = std::chrono::steady_clock::now();
  FILE* left = start("", graph, "left", run_id, 2, 4000);
  FILE* right = start("", graph, "right", run_id, 2, 4000);
  int sl = 0, sr = 0;
  const std::string out_l = finish(left, &sl);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string out_r = finish(right, &sr);
  dds_delete(stuck);
  EXPECT_NE(sl, 0);
  EXPECT_NE(out_l.find("writing on DDS topic " + topic + " has been blocked"), std::string::npos)
      << out_l.substr(out_l.size() > 2000 ? out_l.size() - 2000 : 0);
  // About 7 s in a plain build, 48 s under TSan, which slows every step: the bound
  // only says that it ends; the message says why.
  EXPECT_LT(seconds, 120.0) << "the writing side's exit";
}
