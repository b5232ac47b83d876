// One graph deployed over processes: the same results as in one process, in
// two processes on this machine, and in two network namespaces joined by a
// veth pair (two "hosts"); a peer that dies is reported within 5 s, even when
// an outsider repeats its claim, and even before the run has started; an
// outside writer's frames and lockstep records are dropped and counted, never
// used; a second sample from a channel's own process fails its episode.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <thread>

#include "feudalnav/framework/dds_security.hpp"
#include "feudalnav/framework/dds_transport.hpp"
#include "feudalnav/framework/executor.hpp"
#include "feudalnav/framework/messages.hpp"

namespace intruder {

/// Waits (up to 120 s, for a loaded machine) until run `run_id` is in its episodes: its first
/// lockstep record on pipeline `p`'s control topic (from `actor`, if given:
/// a group writes records only once it has agreed).
bool wait_for_episodes(fn::DdsContext& dds, const std::string& run_id, int p, const std::string& actor = "") {
  const dds_entity_t control = dds.reader(
      dds.topic(fn::message_type<fn_ActorDone>(), "fn_" + fn::topic_safe(run_id) + "_p" + std::to_string(p) + "_control"),
      fn::QosSpec{}, dds.subscriber("*"));  // each group writes its records in its own partition
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  bool running = false;
  while (!running && std::chrono::steady_clock::now() < deadline) {
    for (const auto& r : fn::take_all(control, fn::message_type<fn_ActorDone>())) {
      const char* who = static_cast<const fn_ActorDone*>(r.message.get())->actor;
      running = running || actor.empty() || (who && actor == who);
    }
    if (!running) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  dds_delete(control);
  return running;
}

}  // namespace intruder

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

/// The QoS of a run's claims (run_agreement.cpp), for outsiders that read or write them.
dds_qos_t* claim_qos() {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  return q;
}

FILE* start(const std::string& prefix, const std::string& graph, const std::string& group, const std::string& run_id,
            int episodes, int peer_timeout_ms = 20000, const std::string& security = "") {
  const std::string cmd = prefix + "'" + self_exe() + "' --group-runner '" + graph + "' " + group + " " + run_id + " " +
                          std::to_string(episodes) + " 99 " + std::to_string(peer_timeout_ms) +
                          (security.empty() ? "" : " '" + security + "'") + " 2>&1";
  return popen(cmd.c_str(), "r");
}

std::string finish(FILE* p, int* status) {
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  *status = pclose(p);
  return out;
}

/// Starts a group runner as a child that a test can kill (no shell between).
pid_t start_killable(const std::string& graph, const std::string& group, const std::string& run_id, int episodes) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl(self_exe().c_str(), self_exe().c_str(), "--group-runner", graph.c_str(), group.c_str(), run_id.c_str(),
          std::to_string(episodes).c_str(), "99", static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

/// Kills `victim`, then waits for the other group's runner to end: its output
/// and status, and the seconds it took to notice.
double kill_and_time_the_other(pid_t victim, FILE* other, std::string* out, int* status) {
  kill(victim, SIGKILL);
  waitpid(victim, nullptr, 0);
  const auto killed_at = std::chrono::steady_clock::now();
  *out = finish(other, status);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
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
  const pid_t left = start_killable(graph, "left", run_id, 1000);
  FILE* right = start("", graph, "right", run_id, 1000);
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // well under way
  int status = 0;
  std::string out;
  const double seconds = kill_and_time_the_other(left, right, &out, &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("peer group 'left'"), std::string::npos) << out.substr(out.size() > 2000 ? out.size() - 2000 : 0);
  EXPECT_LT(seconds, 5.0);
}

// A group's claim repeated by an outsider (same nonce, group and settings, as
// forged heartbeats used to be) once the run is under way stops the run,
// naming the participant that repeats it: a claim counts only from the
// participant it is bound to.
TEST(MultiProcess, AnOutsiderRepeatingAGroupsClaimStopsTheRun) {
  std::string yaml = kGraph;
  yaml.replace(yaml.find("max_ticks: 30"), 13, "max_ticks: 100000");
  yaml.replace(yaml.find("end_at: 20"), 10, "end_at: -1");
  const std::string graph = write_graph("claim", yaml);
  const std::string run_id = "mp_claim_" + std::to_string(getpid());
  const pid_t left = start_killable(graph, "left", run_id, 1000);
  FILE* right = start("", graph, "right", run_id, 1000);
  // The outsider reads left's claim (the topic is transient-local) and repeats it.
  fn::DdsContext dds;
  const dds_entity_t topic = dds.topic(&fn_RunAnnounce_desc, "fn_" + fn::topic_safe(run_id) + "_announce");
  dds_qos_t* q = claim_qos();
  const dds_entity_t reader = dds_create_reader(dds.subscriber("*"), topic, q, nullptr);
  const dds_entity_t writer = dds_create_writer(dds.publisher("left"), topic, q, nullptr);  // where left's claim is
  dds_delete_qos(q);
  fn_RunAnnounce copy{};
  std::string group, settings;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (group.empty() && std::chrono::steady_clock::now() < deadline) {
    void* samples[8] = {nullptr};
    dds_sample_info_t infos[8];
    const dds_return_t n = dds_read(reader, samples, infos, 8, 8);
    for (int i = 0; i < n; ++i) {
      const auto* c = static_cast<const fn_RunAnnounce*>(samples[i]);
      if (infos[i].valid_data && c->group && std::string(c->group) == "left") {
        copy.nonce = c->nonce;
        group = c->group;
        settings = c->settings;
      }
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_FALSE(group.empty()) << "left's claim never appeared";
  // Once both groups have agreed (both write records): before, a copy could
  // stand in for left's claim at right, and right would refuse the run.
  ASSERT_TRUE(intruder::wait_for_episodes(dds, run_id, 0, "camera"));
  ASSERT_TRUE(intruder::wait_for_episodes(dds, run_id, 0, "sum"));
  copy.run_id = const_cast<char*>(run_id.c_str());
  copy.group = group.data();
  copy.settings = settings.data();
  std::atomic<bool> stop{false};
  std::thread repeater([&] {
    while (!stop) {
      dds_write(writer, &copy);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));  // under way
  int status = 0;
  std::string out;
  const double seconds = kill_and_time_the_other(left, right, &out, &status);
  stop = true;
  repeater.join();
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("repeats the claim of deploy group 'left'"), std::string::npos)
      << out.substr(out.size() > 2000 ? out.size() - 2000 : 0);
  EXPECT_LT(seconds, 5.0);
}

// An outsider that claims a group before its process starts (its own nonce,
// bound to itself, in the group's partition, with the run's settings copied
// from the other group's claim) is refused by name: the group's process names
// the participant that holds its group, and neither process waits for a peer
// until its timeout.
TEST(MultiProcess, AnOutsiderClaimingAGroupFirstIsRefusedNamingIt) {
  const std::string graph = write_graph("first", kGraph);
  const std::string run_id = "mp_first_" + std::to_string(getpid());
  FILE* right = start("", graph, "right", run_id, 4, 15000);
  fn::DdsContext dds;
  const dds_entity_t topic = dds.topic(&fn_RunAnnounce_desc, "fn_" + fn::topic_safe(run_id) + "_announce");
  dds_qos_t* q = claim_qos();
  const dds_entity_t reader = dds_create_reader(dds.subscriber("*"), topic, q, nullptr);
  const dds_entity_t writer = dds_create_writer(dds.publisher("left"), topic, q, nullptr);
  dds_delete_qos(q);
  std::string settings;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (settings.empty() && std::chrono::steady_clock::now() < deadline) {
    void* samples[8] = {nullptr};
    dds_sample_info_t infos[8];
    const dds_return_t n = dds_read(reader, samples, infos, 8, 8);
    for (int i = 0; i < n; ++i) {
      const auto* c = static_cast<const fn_RunAnnounce*>(samples[i]);
      if (infos[i].valid_data && c->group && std::string(c->group) == "right" && c->settings) settings = c->settings;
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_FALSE(settings.empty()) << "right's claim never appeared";
  dds_guid_t self;
  ASSERT_EQ(dds_get_guid(dds.participant(), &self), DDS_RETCODE_OK);
  char self_text[33];
  for (int i = 0; i < 16; ++i) std::snprintf(self_text + 2 * i, 3, "%02x", self.v[i]);
  fn_RunAnnounce claim{};
  claim.nonce = 0x5eed0f1257c1a11ULL;
  claim.run_id = const_cast<char*>(run_id.c_str());
  claim.group = const_cast<char*>("left");
  claim.settings = settings.data();
  std::memcpy(claim.participant, self.v, sizeof claim.participant);
  ASSERT_EQ(dds_write(writer, &claim), DDS_RETCODE_OK);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));  // the outsider's claim is there first
  const auto started = std::chrono::steady_clock::now();
  FILE* left = start("", graph, "left", run_id, 4, 30000);
  int sl = 0, sr = 0;
  const std::string out_l = finish(left, &sl);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::string out_r = finish(right, &sr);
  // Left's process refuses at once, naming the participant that holds its group.
  EXPECT_NE(sl, 0) << out_l;
  EXPECT_NE(out_l.find("another process already runs deploy group 'left'"), std::string::npos) << out_l;
  EXPECT_NE(out_l.find(self_text), std::string::npos) << "the intruder is not named: " << out_l;
  EXPECT_LT(seconds, 25.0) << "a refusal, not left's 30 s peer timeout";
  // Right refuses too, naming the intruder: as soon as it reads both claims to group left, or, when
  // the refused left was gone before right read it, once the intruder never acknowledged its claim.
  EXPECT_NE(sr, 0) << out_r;
  EXPECT_NE(out_r.find(self_text), std::string::npos) << "the intruder is not named: " << out_r;
  EXPECT_EQ(out_l.find("waited"), std::string::npos) << out_l;
  EXPECT_EQ(out_r.find("waited"), std::string::npos) << out_r;
}

// Two runs started at the same moment with one run id and one seed (four
// processes, two a group) must not both run, and must never pair across runs:
// at most one process a group ends its episodes, and then it is a genuine run
// (results equal to one process's). Every other process is refused by the
// agreement, naming the claim it clashed with (or, when its refused twins left
// before it discovered them, its wait for their group ends), never by a peer
// lost after the run began. The run
// lasts several seconds, so a run that had already ended cannot explain two
// successes.
TEST(MultiProcess, TwoRunsStartedTogetherWithOneIdNeverBothRun) {
  std::string yaml = kGraph;
  yaml.replace(yaml.find("max_ticks: 30"), 13, "max_ticks: 1500");
  yaml.replace(yaml.find("end_at: 20"), 10, "end_at: -1");
  const auto reference = in_process(yaml);
  const std::string graph = write_graph("twice", yaml);
  const std::string run_id = "mp_twice_" + std::to_string(getpid());
  FILE* procs[4] = {start("", graph, "left", run_id, 4, 20000), start("", graph, "right", run_id, 4, 20000),
                    start("", graph, "left", run_id, 4, 20000), start("", graph, "right", run_id, 4, 20000)};
  std::string out[4];
  int status[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i) out[i] = finish(procs[i], &status[i]);
  const int left_ok = (status[0] == 0) + (status[2] == 0), right_ok = (status[1] == 0) + (status[3] == 0);
  const std::string all = out[0] + "\n---\n" + out[1] + "\n---\n" + out[2] + "\n---\n" + out[3];
  EXPECT_LE(left_ok, 1) << "two processes ran group left:\n" << all;
  EXPECT_LE(right_ok, 1) << "two processes ran group right:\n" << all;
  EXPECT_EQ(left_ok, right_ok) << "a group ran without a partner:\n" << all;
  Fingerprint fp;
  for (int i = 0; i < 4; ++i) {
    if (status[i] == 0) {
      add_lines(fp, out[i]);
      continue;
    }
    // Refused for a twin's claim, or for a peer's refusal; or, when the refused
    // processes left before this one had discovered them (discovery is slow on
    // a loaded machine), its wait for the group ends, naming it. Never a run
    // begun and then lost (a peer "gone", an actor waited for).
    const bool clash = out[i].find("another process already runs deploy group") != std::string::npos ||
                       out[i].find("both claim deploy group") != std::string::npos ||
                       out[i].find("two processes run deploy group") != std::string::npos ||
                       out[i].find(") was refused: ") != std::string::npos ||
                       out[i].find("was refused after this process had agreed with it") != std::string::npos ||
                       out[i].find("no process for deploy group(s)") != std::string::npos;
    EXPECT_TRUE(clash) << "process " << i << " was not refused for the other run's claim:\n" << out[i];
    EXPECT_EQ(out[i].find("has gone"), std::string::npos) << "process " << i << " lost a peer:\n" << out[i];
    EXPECT_EQ(out[i].find("waited"), std::string::npos) << "process " << i << " timed out in a tick:\n" << out[i];
  }
  if (left_ok == 1) {
    EXPECT_EQ(fp, reference);
  }
  std::printf("%d of 2 runs ran; the other processes were refused\n", left_ok);
  for (int i = 0; i < 4; ++i)
    if (status[i] != 0) std::printf("process %d: %s", i, out[i].substr(out[i].find("error:")).c_str());
}

// 300 claims an outsider wrote under the run's id (for other run ids inside,
// so the run reads past them) fill the announce readers' limits, and DDS drops
// claims past them: the processes say so, instead of reporting a group that
// never appeared while both are running.
TEST(MultiProcess, AFloodOfDecoyClaimsIsReportedAsAFlood) {
  const std::string graph = write_graph("decoys", kGraph);
  const std::string run_id = "mp_decoys_" + std::to_string(getpid());
  fn::DdsContext dds;
  const dds_entity_t topic = dds.topic(&fn_RunAnnounce_desc, "fn_" + fn::topic_safe(run_id) + "_announce");
  dds_qos_t* q = claim_qos();
  const dds_entity_t writer = dds_create_writer(dds.participant(), topic, q, nullptr);
  dds_delete_qos(q);
  std::string other = "decoy", group = "left", settings = "seed=99\n";
  for (int k = 0; k < 300; ++k) {
    fn_RunAnnounce decoy{};
    decoy.nonce = 1000 + k;
    decoy.run_id = other.data();
    decoy.group = group.data();
    decoy.settings = settings.data();
    ASSERT_EQ(dds_write(writer, &decoy), DDS_RETCODE_OK);
  }
  const auto t0 = std::chrono::steady_clock::now();
  FILE* left = start("", graph, "left", run_id, 4);
  FILE* right = start("", graph, "right", run_id, 4);
  int sl = 0, sr = 0;
  const std::string out_l = finish(left, &sl), out_r = finish(right, &sr);
  EXPECT_NE(sl, 0) << out_l;
  EXPECT_NE(sr, 0) << out_r;
  for (const std::string* out : {&out_l, &out_r})
    EXPECT_NE(out->find("the announcements of run '" + run_id + "' are flooded"), std::string::npos) << *out;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 15.0)
      << "refused only at the start-up timeout (20 s)";
}

// A process that announced itself and died before the run began (here while
// the run waits for a third group that never comes) is reported within 5 s,
// not at the start-up timeout (20 s).
TEST(MultiProcess, APeerThatDiesBeforeTheRunBeginsIsReportedWithinFiveSeconds) {
  std::string yaml = kGraph;
  yaml.replace(yaml.find("  right: [consumer, sum]"), 24, "  right: [consumer]\n  late: [sum]");
  const std::string graph = write_graph("early", yaml);
  const std::string run_id = "mp_early_" + std::to_string(getpid());
  const pid_t left = start_killable(graph, "left", run_id, 4);
  FILE* right = start("", graph, "right", run_id, 4);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // both have announced; "late" never will
  int status = 0;
  std::string out;
  const double seconds = kill_and_time_the_other(left, right, &out, &status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("peer group 'left'"), std::string::npos) << out;
  EXPECT_NE(out.find("has gone"), std::string::npos) << out;
  EXPECT_LT(seconds, 5.0);
}

}  // namespace

// --- An outside participant on a run's topics (issue "Multi-process runs") ---

namespace intruder {

/// Writes well-formed frames on the camera -> consumer channel of pipeline `p`
/// of run `run_id`, stamped (episode, tick) by `stamp(k)` for k < count, once
/// the run's reader is there and its episodes have begun. The deadline is
/// generous: a flood fills the run's reader queue, whose genuine frames then
/// wait for retransmission, so on a loaded machine the run drains it slowly.
void write_frames(const std::string& run_id, int p, int count,
                  const std::function<std::pair<std::uint64_t, std::uint32_t>(int)>& stamp) {
  fn::DdsContext dds;
  const std::string topic = "fn_" + fn::topic_safe(run_id) + "_p" + std::to_string(p) + "_" +
                            fn::topic_safe("camera_frame_to_consumer_frame");
  const dds_entity_t w = dds.writer(dds.topic(fn::message_type<fn_Image>(), topic), fn::QosSpec{});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(180);
  dds_publication_matched_status_t st{};
  while ((dds_get_publication_matched_status(w, &st) != DDS_RETCODE_OK || st.current_count == 0) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_GT(st.current_count, 0u) << "the run's reader on " << topic << " never appeared";
  // Write once the run is in its episodes, as an intruder on a running deployment would.
  ASSERT_TRUE(wait_for_episodes(dds, run_id, p, "sum")) << "the run never started its episodes";  // right's, too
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

// Counts "foreign CHANNEL N" lines of a group runner's output for `channel`.
unsigned long foreign_count(const std::string& out, const std::string& channel) {
  const std::string key = "foreign " + channel + " ";
  const auto at = out.find(key);
  return at == std::string::npos ? 0 : std::stoul(out.substr(at + key.size()));
}

// Frames from a participant that is not the run's process for the channel
// (here: for every tick of the first two episodes of each pipeline) are
// dropped on arrival and counted; every episode is the genuine one.
TEST(MultiProcess, AnOutsideWritersFramesAreDroppedAndCountedNeverUsed) {
  std::string yaml = kGraph;
  yaml.replace(yaml.find("end_at: 20"), 10, "end_at: 25");
  yaml.replace(yaml.find("max_ticks: 30"), 13, "max_ticks: 40");
  const auto reference = in_process(yaml);
  const std::string graph = write_graph("outside", yaml);
  const std::string run_id = "mp_outside_" + std::to_string(getpid());
  FILE* left = start("", graph, "left", run_id, 4);
  FILE* right = start("", graph, "right", run_id, 4);
  std::thread t0([&] { intruder::write_frames(run_id, 0, 52, [](int k) { return std::pair{std::uint64_t(k / 26 * 2), std::uint32_t(k % 26)}; }); });
  intruder::write_frames(run_id, 1, 52, [](int k) { return std::pair{std::uint64_t(k / 26 * 2 + 1), std::uint32_t(k % 26)}; });
  t0.join();
  int sl = 0, sr = 0;
  const std::string out_l = finish(left, &sl), out_r = finish(right, &sr);
  EXPECT_EQ(sl, 0) << out_l;
  EXPECT_EQ(sr, 0) << out_r;
  Fingerprint fp;
  add_lines(fp, out_l);
  add_lines(fp, out_r);
  EXPECT_EQ(fp, reference) << out_r;
  EXPECT_GT(foreign_count(out_r, "camera.frame -> consumer.frame"), 0u) << out_r;
  EXPECT_LE(foreign_count(out_r, "camera.frame -> consumer.frame"), 104u) << out_r;
}

// Lockstep records written by an outsider in an actor's name (the camera
// ending or failing the episode at every tick) are dropped and counted: no
// episode ends early or fails, none deadlocks.
TEST(MultiProcess, ForgedLockstepRecordsAreDroppedAndCountedNeverBelieved) {
  std::string yaml = kGraph;
  yaml.replace(yaml.find("end_at: 20"), 10, "end_at: 60");
  yaml.replace(yaml.find("max_ticks: 30"), 13, "max_ticks: 80");
  const auto reference = in_process(yaml);
  const std::string graph = write_graph("forged", yaml);
  const std::string run_id = "mp_forged_" + std::to_string(getpid());
  FILE* left = start("", graph, "left", run_id, 4);
  FILE* right = start("", graph, "right", run_id, 4);
  {
    fn::DdsContext dds;
    std::vector<dds_entity_t> writers;
    for (int p = 0; p < 2; ++p)
      writers.push_back(dds.writer(dds.topic(fn::message_type<fn_ActorDone>(),
                                             "fn_" + fn::topic_safe(run_id) + "_p" + std::to_string(p) + "_control"),
                                   fn::QosSpec{}));
    // As an intruder on a running deployment: once the run is in its episodes.
    // (A flood before then is in docs/FRAMEWORK.md, "What a process takes from DDS".)
    ASSERT_TRUE(intruder::wait_for_episodes(dds, run_id, 0, "sum"));  // right has agreed too
    fn_ActorDone d{};
    d.actor = const_cast<char*>("camera");
    d.error = const_cast<char*>("forged");
    for (std::uint64_t e = 0; e < 4; ++e)
      for (std::uint32_t t = 0; t < 61; ++t) {
        d.stamp = {e, t};
        d.end_episode = t % 2 == 0;
        d.failed = t % 2 == 1;
        ASSERT_EQ(dds_write(writers[e % 2], &d), DDS_RETCODE_OK);
      }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  int sl = 0, sr = 0;
  const std::string out_l = finish(left, &sl), out_r = finish(right, &sr);
  EXPECT_EQ(sl, 0) << out_l;
  EXPECT_EQ(sr, 0) << out_r;
  Fingerprint fp;
  add_lines(fp, out_l);
  add_lines(fp, out_r);
  EXPECT_EQ(fp, reference) << out_r;
  EXPECT_GT(foreign_count(out_l, "control") + foreign_count(out_r, "control"), 0u) << out_l << out_r;
}

// Two samples for one (episode, tick) from the channel's own process (the
// camera writes twice at tick 5) fail that episode with a clear error, in every
// episode; the same graph in one process simply delivers both.
TEST(MultiProcess, ASecondSampleForATickFromItsOwnProcessFailsTheEpisode) {
  std::string yaml = kGraph;
  yaml.replace(yaml.find("end_at: 20"), 10, "end_at: 20, twice_at: 5");
  const auto in_one = in_process(yaml);
  for (const auto& [key, value] : in_one) EXPECT_EQ(key.find("status"), std::string::npos) << value;
  const std::string graph = write_graph("twice", yaml);
  const std::string run_id = "mp_twice_" + std::to_string(getpid());
  FILE* left = start("", graph, "left", run_id, 4);
  FILE* right = start("", graph, "right", run_id, 4);
  int sl = 0, sr = 0;
  const std::string out_l = finish(left, &sl), out_r = finish(right, &sr);
  int failed = 0;
  std::istringstream lines(out_r);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("{\"episode\":", 0) != 0) continue;
    EXPECT_NE(line.find("\"status\":\"failed\""), std::string::npos) << line;
    EXPECT_NE(line.find("a second sample for episode"), std::string::npos) << line;
    EXPECT_NE(line.find("tick 5 on DDS channel camera.frame -> consumer.frame"), std::string::npos) << line;
    ++failed;
  }
  EXPECT_EQ(failed, 4) << out_r;
}

#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
constexpr long kFloodBoundMb = 120;  // sanitizers' shadow memory counts in the resident set
#else
constexpr long kFloodBoundMb = 40;
#endif

// An outsider's flood of frames stamped for an episode no pipeline runs, or
// ticks far ahead, is dropped on arrival and counted: the run's results are
// untouched and the consumer's peak memory stays within 40 MB of a run without
// the flood, 120 MB under a sanitizer (600 frames of 300 KB, 184 MB: kept, they
// would add more than that).
TEST(MultiProcess, AFloodForEpisodesNoPipelineRunsIsDroppedAndCounted) {
  std::string yaml = kGraph;
  yaml.replace(yaml.find("end_at: 20"), 10, "end_at: 60");
  yaml.replace(yaml.find("max_ticks: 30"), 13, "max_ticks: 80");
  const auto reference = in_process(yaml);
  const std::string graph = write_graph("flood", yaml);
  const std::string run_id = "mp_flood_" + std::to_string(getpid());
  // The flood slows the run (its frames share the reader queue with the
  // genuine ones), so a loaded machine needs a longer peer timeout than 20 s.
  const int peer_timeout_ms = 120000;
  FILE* left = start("", graph, "left", run_id, 4, peer_timeout_ms);
  FILE* right = start("", graph, "right", run_id, 4, peer_timeout_ms);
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
  // A channel's reader holds at most 64 samples (20 MB) however fast the flood
  // comes; measured here 3-6 MB above the quiet run in a plain build, 44 MB under
  // ThreadSanitizer, whose shadow memory multiplies what the queue touches.
  EXPECT_LT(peak_kb(out_r), peak_kb(quiet_r) + kFloodBoundMb * 1024) << "the flood is 184 MB; it must not be kept";
  // Those that arrive after the last episode stay in the reader, uncounted.
  const unsigned long ignored = foreign_count(out_r, "camera.frame -> consumer.frame");
  EXPECT_GE(ignored, 300u) << out_r;
  EXPECT_LE(ignored, 600u) << out_r;
  std::printf("consumer peak memory: %.1f MB without the flood, %.1f MB with it; %lu frames dropped and counted\n",
              peak_kb(quiet_r) / 1024.0, peak_kb(out_r) / 1024.0, ignored);
}

/// An outside participant's reliable keep-all reader on a frame topic, whose
/// queue is full after two frames: it holds the writer back until it takes.
dds_entity_t outside_frame_reader(fn::DdsContext& dds, const std::string& topic) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_resource_limits(q, 2, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  const dds_entity_t r = dds_create_reader(dds.participant(), dds.topic(fn::message_type<fn_Image>(), topic), q, nullptr);
  dds_delete_qos(q);
  return r;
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
  const dds_entity_t stuck = outside_frame_reader(dds, topic);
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
  // The stalled reader is told apart from the run's own: it is not a process of this run.
  fn::DdsContext* self = &dds;
  dds_guid_t outsider{};
  dds_get_guid(self->participant(), &outsider);
  EXPECT_NE(out_l.find("participant " + fn::guid_text(outsider) + " (not a process of this run)"), std::string::npos)
      << out_l.substr(out_l.size() > 2000 ? out_l.size() - 2000 : 0);
  EXPECT_NE(out_l.find("(deploy group 'right')"), std::string::npos) << out_l.substr(out_l.size() > 2000 ? out_l.size() - 2000 : 0);
  // The other side blames nobody wrongly: it names the actor's group and says its process is alive.
  EXPECT_NE(out_r.find("of deploy group 'left' at tick"), std::string::npos) << out_r.substr(out_r.size() > 2000 ? out_r.size() - 2000 : 0);
  // About 7 s in a plain build, 48 s under TSan, which slows every step: the bound
  // only says that it ends; the message says why.
  EXPECT_LT(seconds, 120.0) << "the writing side's exit";
}

// A reader outside the run that takes its samples slowly (one frame every
// 100 ms) slows a deployed run without failing it: the run says so at its
// end, with the topic, the time its writes waited and the reader's participant.
TEST(MultiProcess, ASlowOutsideReaderIsReportedWithTheTimeItCost) {
  const std::string graph = write_graph("slow", kGraph);
  const std::string run_id = "mp_slow_" + std::to_string(getpid());
  fn::DdsContext dds;
  const std::string topic = "fn_" + fn::topic_safe(run_id) + "_p0_" + fn::topic_safe("camera_frame_to_consumer_frame");
  const dds_entity_t slow = outside_frame_reader(dds, topic);
  ASSERT_GT(slow, 0);
  std::atomic<bool> stop{false};
  std::thread taker([&] {
    while (!stop) {
      void* samples[1] = {nullptr};
      dds_sample_info_t info;
      if (dds_take(slow, samples, &info, 1, 1) > 0) dds_return_loan(slow, samples, 1);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  FILE* left = start("", graph, "left", run_id, 2, 20000);
  FILE* right = start("", graph, "right", run_id, 2, 20000);
  int sl = 0, sr = 0;
  const std::string out_l = finish(left, &sl), out_r = finish(right, &sr);
  stop = true;
  taker.join();
  EXPECT_EQ(sl, 0) << out_l;
  EXPECT_EQ(sr, 0) << out_r;
  dds_guid_t outsider{};
  dds_get_guid(dds.participant(), &outsider);
  const std::string line = "blocked " + topic + " ";
  const auto at = out_l.find(line);
  ASSERT_NE(at, std::string::npos) << out_l.substr(out_l.size() > 2000 ? out_l.size() - 2000 : 0);
  EXPECT_GE(std::atof(out_l.c_str() + at + line.size()), 0.5) << out_l.substr(at, 300);
  EXPECT_NE(out_l.find("participant " + fn::guid_text(outsider) + " (not a process of this run)", at), std::string::npos)
      << out_l.substr(at, 300);
}

// --- DDS Security ---------------------------------------------------------

// With DDS Security (a directory from make_security_dir, as `feudalnav
// security init` makes it), a participant without a certificate neither reads
// a channel nor injects a sample: its reader receives nothing and its writer
// matches no reader. The results are bit-identical to a run in one process.
TEST(MultiProcess, SecureRunKeepsOutParticipantsWithoutACertificate) {
  if (std::system("command -v openssl > /dev/null") != 0) GTEST_SKIP() << "openssl is not installed; skipped";
  std::string yaml = kGraph;
  yaml.replace(yaml.find("end_at: 20"), 10, "end_at: 100");
  yaml.replace(yaml.find("max_ticks: 30"), 13, "max_ticks: 120");
  const auto reference = in_process(yaml);
  const std::string graph = write_graph("secure", yaml);
  const std::string dir = ::testing::TempDir() + "/mp_secure_" + std::to_string(getpid());
  fn::SecurityInit init;
  init.dir = dir;
  init.observers = {"watcher"};
  fn::make_security_dir(fn::load_graph_file(graph), init);
  const std::string run_id = "mp_secure_" + std::to_string(getpid());
  FILE* left = start("", graph, "left", run_id, 4, 20000, dir);
  FILE* right = start("", graph, "right", run_id, 4, 20000, dir);
  std::size_t read = 0;
  std::uint32_t matched_readers = 0;
  {
    fn::DdsContext plain;
    const std::string topic = "fn_" + fn::topic_safe(run_id) + "_p0_" + fn::topic_safe("camera_frame_to_consumer_frame");
    const dds_entity_t t = plain.topic(fn::message_type<fn_Image>(), topic);
    const dds_entity_t r = plain.reader(t, fn::QosSpec{});
    const dds_entity_t w = plain.writer(t, fn::QosSpec{});
    auto img = fn::make_image(320, 240, 4, 0);
    img->data._buffer[0] = 0xEE;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    dds_instance_handle_t own_writer = 0, own_reader = 0;
    dds_get_instance_handle(w, &own_writer);
    dds_get_instance_handle(r, &own_reader);
    for (std::uint32_t k = 0; std::chrono::steady_clock::now() < until; ++k) {
      // The outsider's own reader and writer match each other: only the run's count.
      for (const auto& s : fn::take_all(r, fn::message_type<fn_Image>())) read += s.publication != own_writer;
      dds_instance_handle_t readers[8];
      const dds_return_t n = dds_get_matched_subscriptions(w, readers, 8);
      std::uint32_t others = 0;
      for (int i = 0; i < std::min<int>(n, 8); ++i) others += readers[i] != own_reader;
      matched_readers = std::max(matched_readers, others);
      img->stamp = {k % 4, k % 100};
      dds_write(w, img.get());
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  int sl = 0, sr = 0;
  const std::string out_l = finish(left, &sl), out_r = finish(right, &sr);
  EXPECT_EQ(sl, 0) << out_l;
  EXPECT_EQ(sr, 0) << out_r;
  Fingerprint fp;
  add_lines(fp, out_l);
  add_lines(fp, out_r);
  EXPECT_EQ(fp, reference) << out_r;
  EXPECT_EQ(read, 0u) << "a participant without a certificate read the run's frames";
  EXPECT_EQ(matched_readers, 0u) << "a participant without a certificate matched the run's reader";
  EXPECT_EQ(foreign_count(out_r, "camera.frame -> consumer.frame"), 0u) << out_r;

  // A certified identity without permission for the channel cannot read it:
  // neither an observer nor the group that writes it (it may publish, not
  // subscribe); the consumer's own identity can.
  auto probe = [&](const std::string& identity) {
    int status = 0;
    FILE* p = popen(("'" + self_exe() + "' --secure-reader '" + dir + "' " + identity + " fn_" + run_id +
                     "_p0_camera_frame_to_consumer_frame 2>&1")
                        .c_str(),
                    "r");
    return finish(p, &status);
  };
  EXPECT_NE(probe("watcher").find("reader refused: "), std::string::npos) << probe("watcher");
  EXPECT_NE(probe("left").find("reader refused: "), std::string::npos) << probe("left");
  EXPECT_NE(probe("right").find("reader created"), std::string::npos) << probe("right");
  std::filesystem::remove_all(dir);
}

// Inside DDS Security, one group's certificate cannot stand in for another
// group: it may write claims (and lockstep records) only in the partition of
// its own name, and a claim for another group from there is refused, naming
// the participant and the partition.
TEST(MultiProcess, AGroupsCertificateCannotClaimAnotherGroup) {
  if (std::system("command -v openssl > /dev/null") != 0) GTEST_SKIP() << "openssl is not installed; skipped";
  const std::string graph = write_graph("impostor", kGraph);
  const std::string dir = ::testing::TempDir() + "/mp_impostor_" + std::to_string(getpid());
  fn::SecurityInit init;
  init.dir = dir;
  fn::make_security_dir(fn::load_graph_file(graph), init);
  const std::string run_id = "mp_impostor_" + std::to_string(getpid());
  FILE* left = start("", graph, "left", run_id, 4, 15000, dir);
  // The impostor holds left's certificate and claims right, the group left waits for.
  FILE* impostor = popen(("'" + self_exe() + "' --secure-claimer '" + dir + "' left " + run_id + " right 6 2>&1").c_str(), "r");
  int sl = 0, si = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string out_l = finish(left, &sl);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string out_i = finish(impostor, &si);
  EXPECT_NE(out_i.find("claim in partition right refused"), std::string::npos) << out_i;
  EXPECT_NE(out_i.find("claim written: Success"), std::string::npos) << out_i;
  EXPECT_NE(sl, 0) << out_l;
  EXPECT_NE(out_l.find("claims deploy group 'right' of run '" + run_id + "' from DDS partition 'left'"), std::string::npos)
      << out_l;
  EXPECT_EQ(out_l.find("\"status\":\"ok\""), std::string::npos) << "left ran episodes with an impostor: " << out_l;
  EXPECT_LT(seconds, 14.0) << "refused only at the peer timeout";
  std::filesystem::remove_all(dir);
}

#include "feudalnav/framework/run_agreement.hpp"

namespace {

// Processes agree on a graph's digest before a deployed run: every setting
// that changes results must change it (max_ticks was missed), and so must the
// contents of a file a parameter names (other weights under the same name).
TEST(RunAgreement, TheGraphDigestCoversMaxTicksAndTheFilesParametersName) {
  const std::string weights = ::testing::TempDir() + "/digest_weights_" + std::to_string(::getpid()) + ".bin";
  std::ofstream(weights) << "weights one";
  const std::string text = "name: d\nmax_ticks: 10\nactors:\n  a: {type: Counter, params: {label: " + weights +
                           "}}\n  b: {type: Accumulator}\nconnect:\n  - a.count -> b.value\n";
  const std::string base = fn::graph_digest(fn::parse_graph(text, "d.yaml"));
  EXPECT_EQ(base, fn::graph_digest(fn::parse_graph(text, "other-name.yaml"))) << "the file name is not a setting";
  std::string ticks = text;
  ticks.replace(ticks.find("max_ticks: 10"), 13, "max_ticks: 11");
  EXPECT_NE(base, fn::graph_digest(fn::parse_graph(ticks, "d.yaml"))) << "max_ticks is not in the digest";
  std::ofstream(weights) << "weights two";
  EXPECT_NE(base, fn::graph_digest(fn::parse_graph(text, "d.yaml"))) << "a named file's contents are not in the digest";
  std::remove(weights.c_str());
}

// A process starts only once every other group's process has read its claim:
// one that found a running run's consumer before the process already running
// its own group must not join that run (the consumer, agreed long ago, never
// lists the newcomer's nonce).
TEST(RunAgreement, AProcessStartsOnlyOnceThePeerListsItsClaim) {
  const std::string run_id = "ack" + std::to_string(::getpid());
  const fn::RunSettings settings = {{"seed", "1"}};
  fn::DdsContext mine, theirs;
  fn::RunAgreement camera(mine, run_id, "camera", {"camera", "consumer"}, settings);

  // The consumer's claim, written as its process would, but that never lists the camera.
  const dds_entity_t topic = theirs.topic(&fn_RunAnnounce_desc, "fn_" + fn::topic_safe(run_id) + "_announce");
  dds_qos_t* q = claim_qos();
  const dds_entity_t writer = dds_create_writer(theirs.publisher("consumer"), topic, q, nullptr);
  dds_delete_qos(q);
  dds_guid_t guid{};
  ASSERT_EQ(dds_get_guid(theirs.participant(), &guid), DDS_RETCODE_OK);
  fn_RunAnnounce claim{};
  claim.nonce = 12345;
  std::string id = run_id, group = "consumer", text = "seed=1\n";
  claim.run_id = id.data();
  claim.group = group.data();
  claim.settings = text.data();
  std::memcpy(claim.participant, guid.v, 16);
  ASSERT_EQ(dds_write(writer, &claim), DDS_RETCODE_OK);

  try {
    camera.agree(std::chrono::milliseconds(2000));
    FAIL() << "the camera started although the consumer never read its claim";
  } catch (const fn::PeerLost& e) {
    EXPECT_NE(std::string(e.what()).find("deploy group(s) consumer of run '" + run_id + "' has not read this process's claim"),
              std::string::npos)
        << e.what();
  }

  // Once the consumer lists the camera's nonce, the camera starts.
  std::uint64_t heard = camera.nonce();
  claim.heard._buffer = &heard;
  claim.heard._length = claim.heard._maximum = 1;
  ASSERT_EQ(dds_write(writer, &claim), DDS_RETCODE_OK);
  EXPECT_NO_THROW(camera.agree(std::chrono::milliseconds(10000)));
}

}  // namespace

namespace {
// A process that was refused and has gone still tells why: its claim's
// settings are read after its writer left, so the other side refuses naming
// the difference instead of waiting for a group that never comes.
TEST(RunAgreement, AGoneProcessClaimStillRefusesADifference) {
  const std::string run_id = "gone" + std::to_string(::getpid());
  fn::DdsContext a, b;
  auto camera = std::make_unique<fn::RunAgreement>(a, run_id, "camera", std::vector<std::string>{"camera", "consumer"},
                                                   fn::RunSettings{{"seed", "1"}});
  fn::RunAgreement consumer(b, run_id, "consumer", {"camera", "consumer"}, fn::RunSettings{{"seed", "2"}});
  // The camera's claim reaches the consumer's reader, then the camera goes.
  for (int i = 0; i < 200; ++i) {
    try {
      camera->agree(std::chrono::milliseconds(10));
    } catch (const fn::RunRefused&) {
      break;  // it read the consumer's claim: discovery is done both ways once its own is acknowledged
    } catch (const std::exception&) {
    }
  }
  camera.reset();
  try {
    consumer.agree(std::chrono::milliseconds(5000));
    FAIL() << "agreed with a process of other settings";
  } catch (const fn::RunRefused& e) {
    // "a process for deploy group 'camera' (gone)", or "deploy group 'camera'" if read before its end arrived
    EXPECT_NE(std::string(e.what()).find("of run '" + run_id + "' runs with seed = 1, this process (group 'consumer') with seed = 2"),
              std::string::npos)
        << e.what();
  }
}
}  // namespace
