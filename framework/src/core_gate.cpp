#include "feudalnav/framework/core_gate.hpp"

#include <algorithm>
#include <stdexcept>

namespace fn {

CoreGate::CoreGate(int cores) : cores_(std::max(1, cores)), free_cores_(cores_) {}
CoreGate::~CoreGate() = default;

void CoreGate::take_core(std::unique_lock<std::mutex>& lock) {
  changed_.wait(lock, [&] { return free_cores_ > 0; });
  --free_cores_;
}

void CoreGate::add_runners(int n) {
  std::lock_guard<std::mutex> lock(mutex_);
  running_ += n;
}

void CoreGate::enter() {
  std::unique_lock<std::mutex> lock(mutex_);
  take_core(lock);
}

void CoreGate::leave() {
  std::unique_lock<std::mutex> lock(mutex_);
  --running_;
  ++free_cores_;
  // The leaver may have been the last thread not waiting in a queue.
  if (running_ > 0 && waiting_ == running_ && !batch_running_) run_a_batch(lock);
  changed_.notify_all();
}

BatchQueue& CoreGate::queue(const std::string& key, BatchQueue::Run run) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& q = queues_[key];
  if (!q) q.reset(new BatchQueue(*this, std::move(run)));
  return *q;
}

void CoreGate::run_a_batch(std::unique_lock<std::mutex>& lock) {
  BatchQueue* fullest = nullptr;
  for (auto& [key, q] : queues_)
    if (!q->pending_.empty() && (!fullest || q->pending_.size() > fullest->pending_.size())) fullest = q.get();
  if (!fullest) return;
  std::vector<BatchQueue::Pending*> batch;
  batch.swap(fullest->pending_);
  batch_running_ = true;
  --free_cores_;  // every running thread waits, so a core is free
  lock.unlock();
  std::vector<void*> requests;
  for (auto* p : batch) requests.push_back(p->request);
  std::exception_ptr error;
  try {
    fullest->run_(requests);
  } catch (...) {
    error = std::current_exception();
  }
  lock.lock();
  ++free_cores_;
  ++fullest->batches_;
  fullest->requests_ += batch.size();
  for (auto* p : batch) p->done = true, p->error = error;
  waiting_ -= int(batch.size());  // answered: they run again (after taking a core), not wait
  batch_running_ = false;
  changed_.notify_all();
}

void CoreGate::submit(BatchQueue& q, void* request) {
  BatchQueue::Pending mine{request, false, nullptr};
  std::unique_lock<std::mutex> lock(mutex_);
  q.pending_.push_back(&mine);
  ++waiting_;
  ++free_cores_;  // give the core back while waiting
  changed_.notify_all();
  while (!mine.done) {
    if (waiting_ == running_ && !batch_running_) run_a_batch(lock);
    else changed_.wait(lock);
  }
  take_core(lock);
  if (mine.error) std::rethrow_exception(mine.error);
}

std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> CoreGate::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> out;
  for (const auto& [key, q] : queues_) out[key] = {q->batches_, q->requests_};
  return out;
}

void BatchQueue::submit(void* request) { gate_.submit(*this, request); }

std::uint64_t BatchQueue::batches() const {
  std::lock_guard<std::mutex> lock(gate_.mutex_);
  return batches_;
}
std::uint64_t BatchQueue::requests() const {
  std::lock_guard<std::mutex> lock(gate_.mutex_);
  return requests_;
}

}  // namespace fn
