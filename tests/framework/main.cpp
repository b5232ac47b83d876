// Test main. With `--group-runner GRAPH GROUP RUN_ID EPISODES SEED [PEER_TIMEOUT_MS [SECURITY_DIR]]`
// the binary instead runs one deploy group of a graph and prints each result as
// a JSON line: the multi-process tests start two of these. With
// `--secure-reader DIR IDENTITY TOPIC` it joins DDS as IDENTITY of a security
// directory and tries to read an image topic, printing what DDS allowed. With
// `--secure-claimer DIR IDENTITY RUN_ID GROUP SECONDS` it joins as IDENTITY and
// claims GROUP of the run: first in GROUP's partition, then (DDS refusing that)
// in IDENTITY's own, printing what DDS allowed, and keeps the claim SECONDS.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "feudalnav/framework/dds_security.hpp"
#include "feudalnav/framework/dds_transport.hpp"
#include "feudalnav/framework/executor.hpp"
#include "feudalnav/framework/messages.hpp"

int main(int argc, char** argv) {
  if (argc >= 7 && std::strcmp(argv[1], "--group-runner") == 0) {
    try {
      fn::GraphSpec g = fn::load_graph_file(argv[2]);
      fn::ExecutorOptions o;
      o.group = argv[3];
      o.run_id = argv[4];
      o.digest = true;
      o.pipelines = 2;
      o.peer_timeout = std::chrono::milliseconds(argc >= 8 ? std::atoi(argv[7]) : 20000);
      if (argc >= 9) o.security_dir = argv[8];
      fn::Executor ex(g, o);
      auto results = ex.run(fn::make_episodes(std::atoi(argv[5]), std::strtoull(argv[6], nullptr, 10)),
                            [](const fn::EpisodeResult& r) { std::cout << r.to_json() << std::endl; });
      for (const auto& [channel, n] : ex.ignored()) std::cout << "ignored " << channel << " " << n << std::endl;
      for (const auto& [channel, n] : ex.foreign()) std::cout << "foreign " << channel << " " << n << std::endl;
      for (const auto& [topic, b] : ex.blocked_writes())
        std::cout << "blocked " << topic << " " << b.first << " " << b.second << std::endl;
      // Peak resident memory, for the tests that bound it.
      std::ifstream status("/proc/self/status");
      for (std::string line; std::getline(status, line);)
        if (line.rfind("VmHWM:", 0) == 0) std::cout << "peak_rss_kb " << std::atol(line.c_str() + 6) << std::endl;
      if (!ex.aborted().empty()) {
        std::cerr << "aborted: " << ex.aborted() << std::endl;
        std::_Exit(3);  // as `feudalnav run`: no lingering for a dead peer
      }
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << std::endl;
      return 1;
    }
  }
  if (argc == 5 && std::strcmp(argv[1], "--secure-reader") == 0) {
    try {
      dds_qos_t* qos = fn::security_qos(argv[2], argv[3]);
      fn::DdsContext dds(0, qos);
      dds_delete_qos(qos);
      // Access control may refuse the topic itself, or the reader on it.
      const dds_entity_t t = dds_create_topic(dds.participant(), &fn_Image_desc, argv[4], nullptr, nullptr);
      const dds_entity_t r = t < 0 ? t : dds_create_reader(dds.participant(), t, nullptr, nullptr);
      std::cout << (r < 0 ? std::string("reader refused: ") + dds_strretcode(r) : std::string("reader created"))
                << std::endl;
      return 0;
    } catch (const std::exception& e) {
      std::cout << "error: " << e.what() << std::endl;
      return 1;
    }
  }
  if (argc == 7 && std::strcmp(argv[1], "--secure-claimer") == 0) {
    try {
      const std::string identity = argv[3], run_id = argv[4], group = argv[5];
      dds_qos_t* qos = fn::security_qos(argv[2], identity);
      fn::DdsContext dds(0, qos);
      dds_delete_qos(qos);
      const dds_entity_t t = dds.topic(&fn_RunAnnounce_desc, "fn_" + fn::topic_safe(run_id) + "_announce");
      dds_qos_t* q = dds_create_qos();
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_entity_t w = dds_create_writer(dds.publisher(group), t, q, nullptr);
      std::cout << (w < 0 ? "claim in partition " + group + " refused: " + dds_strretcode(w)
                          : "claim in partition " + group + " allowed")
                << std::endl;
      if (w < 0) w = dds_create_writer(dds.publisher(identity), t, q, nullptr);
      dds_delete_qos(q);
      if (w < 0) throw std::runtime_error(std::string("no claim writer: ") + dds_strretcode(w));
      dds_guid_t guid{};
      dds_get_guid(dds.participant(), &guid);
      std::string id = run_id, g = group, settings = "seed=99\n";
      fn_RunAnnounce claim{};
      claim.nonce = 4242;
      claim.run_id = id.data();
      claim.group = g.data();
      claim.settings = settings.data();
      std::memcpy(claim.participant, guid.v, 16);
      std::cout << "claim written: " << dds_strretcode(dds_write(w, &claim)) << std::endl;
      dds_sleepfor(DDS_SECS(std::atoi(argv[6])));
      return 0;
    } catch (const std::exception& e) {
      std::cout << "error: " << e.what() << std::endl;
      return 1;
    }
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
