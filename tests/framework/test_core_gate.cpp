// CoreGate and BatchQueue: pipelines over fewer cores batch their requests,
// every request is answered, two queues cannot deadlock, and no more threads
// compute at once than there are cores.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "feudalnav/framework/core_gate.hpp"

namespace {

struct Square {
  int in = 0, out = 0;
};

TEST(CoreGate, FourPipelinesOnTwoCoresBatchTheirRequestsAndEachGetsItsAnswer) {
  fn::CoreGate gate(2);
  std::atomic<int> computing{0}, most{0};
  std::vector<std::size_t> sizes;
  auto& q = gate.queue("square", [&](const std::vector<void*>& reqs) {
    sizes.push_back(reqs.size());  // batches run one at a time
    for (void* r : reqs) static_cast<Square*>(r)->out = static_cast<Square*>(r)->in * static_cast<Square*>(r)->in;
  });
  std::vector<std::thread> threads;
  std::atomic<int> wrong{0};
  gate.add_runners(4);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      gate.enter();
      for (int i = 0; i < 50; ++i) {
        const int now = ++computing;
        int seen = most.load();
        while (now > seen && !most.compare_exchange_weak(seen, now)) {}
        --computing;
        Square s{t * 1000 + i};
        q.submit(&s);
        if (s.out != s.in * s.in) ++wrong;
      }
      gate.leave();
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(wrong, 0);
  EXPECT_LE(most, 2) << "more threads computed at once than the gate has cores";
  EXPECT_EQ(q.requests(), 200u);
  // Every thread waits for every other, so each batch holds all four pipelines' requests.
  for (std::size_t s : sizes) EXPECT_EQ(s, 4u);
}

TEST(CoreGate, PipelinesWaitingInDifferentQueuesNeverDeadlock) {
  fn::CoreGate gate(2);
  int ran = 0;
  auto& a = gate.queue("a", [&](const std::vector<void*>& r) { ran += int(r.size()); });
  auto& b = gate.queue("b", [&](const std::vector<void*>& r) { ran += int(r.size()); });
  std::vector<std::thread> threads;
  gate.add_runners(5);
  for (int t = 0; t < 5; ++t)
    threads.emplace_back([&, t] {
      gate.enter();
      for (int i = 0; i < 30 + t; ++i) ((i + t) % 2 ? a : b).submit(nullptr);  // uneven lengths: some leave early
      gate.leave();
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(ran, 5 * 30 + 10);
}

TEST(CoreGate, ABatchThatThrowsFailsEachOfItsRequests) {
  fn::CoreGate gate(1);
  auto& q = gate.queue("bad", [](const std::vector<void*>&) { throw std::runtime_error("model exploded"); });
  std::atomic<int> caught{0};
  std::vector<std::thread> threads;
  gate.add_runners(3);
  for (int t = 0; t < 3; ++t)
    threads.emplace_back([&] {
      gate.enter();
      try {
        q.submit(nullptr);
      } catch (const std::runtime_error& e) {
        if (std::string(e.what()) == "model exploded") ++caught;
      }
      gate.leave();
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(caught, 3);
}

}  // namespace
