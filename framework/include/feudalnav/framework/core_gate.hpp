// Cores shared by pipeline threads, and batches across pipelines.
//
// The executor runs K pipelines, each on a thread of its own, over N cores: a
// thread computes only while it holds one of the gate's N cores. A request
// submitted to a BatchQueue gives the core back while it waits, so that the
// other pipelines can run up to the same point; when every running pipeline
// is waiting in some queue, the fullest queue runs all its requests as one
// batch (on one core) and the waiters take cores again. A batch therefore
// holds one request from each pipeline that reached it, never waits on a
// timer, and cannot deadlock: some pipeline is always computing or a batch is
// running. Results must not depend on a batch's make-up (the caller's duty:
// the networks compute each sample alike whatever the batch).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace fn {

class CoreGate;

/// Requests of several pipelines, run together. Obtained from CoreGate::queue().
class BatchQueue {
 public:
  /// Runs a batch: every pointer is one submitter's request (and its reply).
  using Run = std::function<void(const std::vector<void*>& requests)>;
  /// Blocks until `request` has been run in a batch; rethrows what the batch threw.
  void submit(void* request);
  /// Batches run so far and requests in them (for benchmarks).
  std::uint64_t batches() const;
  std::uint64_t requests() const;

 private:
  friend class CoreGate;
  BatchQueue(CoreGate& gate, Run run) : gate_(gate), run_(std::move(run)) {}
  struct Pending {
    void* request;
    bool done = false;
    std::exception_ptr error;
  };
  CoreGate& gate_;
  Run run_;
  std::vector<Pending*> pending_;
  std::uint64_t batches_ = 0, requests_ = 0;
};

class CoreGate {
 public:
  explicit CoreGate(int cores);
  ~CoreGate();
  CoreGate(const CoreGate&) = delete;
  CoreGate& operator=(const CoreGate&) = delete;

  /// Declares `n` more pipeline threads before they start, so that no batch
  /// runs before every one of them had its chance to join it.
  void add_runners(int n);
  /// A declared thread starts: it waits for a core.
  void enter();
  /// The thread is done for good: it gives its core back and no longer counts.
  void leave();
  /// The batch queue named `key`, made with `run` on first use.
  BatchQueue& queue(const std::string& key, BatchQueue::Run run);
  int cores() const { return cores_; }
  /// Per queue: (batches run, requests answered), for benchmarks and tests.
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> stats() const;

 private:
  friend class BatchQueue;
  void submit(BatchQueue& q, void* request);
  /// With every running thread waiting: runs the fullest queue's batch (lock held on entry and exit).
  void run_a_batch(std::unique_lock<std::mutex>& lock);
  void take_core(std::unique_lock<std::mutex>& lock);

  const int cores_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  int free_cores_, running_ = 0, waiting_ = 0;
  bool batch_running_ = false;
  std::map<std::string, std::unique_ptr<BatchQueue>> queues_;
};

}  // namespace fn
