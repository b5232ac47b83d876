// One graph deployed over processes: the same results as in one process, in
// two processes on this machine, and in two network namespaces joined by a
// veth pair (two "hosts"); a peer that dies is reported within 5 s.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "feudalnav/framework/executor.hpp"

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
            int episodes) {
  const std::string cmd = prefix + "'" + self_exe() + "' --group-runner '" + graph + "' " + group + " " + run_id + " " +
                          std::to_string(episodes) + " 99 2>&1";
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
