#include "server/worker_pool.hpp"

#include <utility>

namespace labrador::server {

WorkerPool::WorkerPool(unsigned threads) {
  for (unsigned i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  ready_.notify_all();
  workers_.clear();  // joins
}

bool WorkerPool::submit(std::vector<std::function<void()>> jobs) {
  {
    const std::lock_guard lock(mutex_);
    if (stopping_) return false;
    for (std::function<void()>& job : jobs) queue_.push_back(std::move(job));
  }
  ready_.notify_all();
  return true;
}

void WorkerPool::work() {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    job();
  }
}

}  // namespace labrador::server
