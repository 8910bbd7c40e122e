// server/worker_pool.hpp — a fixed set of threads running queued jobs.
//
// Runs of the workbench go here rather than onto the HTTP threads, so that a
// long run never holds a connection and the number of runs computed at once
// is bounded. The queue's bound is the RunStore's (server/run_store.hpp),
// which counts the runs still waiting: a run cancelled while queued frees its
// place at once, though its job stays here until a thread skips it.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace labrador::server {

class WorkerPool {
 public:
  explicit WorkerPool(unsigned threads);
  // Jobs still queued are dropped; running ones are waited for (cancel them first).
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Queues all of `jobs`; false once the pool is being destroyed.
  bool submit(std::vector<std::function<void()>> jobs);

 private:
  void work();

  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> queue_;
  bool stopping_ = false;
  std::vector<std::jthread> workers_;
};

}  // namespace labrador::server
