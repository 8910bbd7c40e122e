// server/worker_pool.hpp — a fixed set of threads running queued jobs.
//
// Runs of the workbench go here rather than onto the HTTP threads, so that a
// long run never holds a connection and the number of runs computed at once
// is bounded. The queue is bounded too: submit() refuses work when full (the
// server answers 429) instead of letting requests pile up without limit.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace labrador::server {

class WorkerPool {
 public:
  WorkerPool(unsigned threads, std::size_t max_queued);
  // Jobs still queued are dropped; running ones are waited for (cancel them first).
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Queues all of `jobs`, or none of them when they do not fit: false.
  bool submit(std::vector<std::function<void()>> jobs);

 private:
  void work();

  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> queue_;
  std::size_t max_queued_;
  bool stopping_ = false;
  std::vector<std::jthread> workers_;
};

}  // namespace labrador::server
