#include "studies/batch.hpp"

#include <malloc.h>

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace labrador::studies {

void keep_freed_memory() noexcept { mallopt(M_TRIM_THRESHOLD, 1 << 30); }

unsigned default_threads() noexcept {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : n;
}

void parallel_for(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& job,
                  const std::function<void(std::size_t)>& done) {
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::mutex mutex;
  std::exception_ptr failure;
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        job(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      ++finished;
      if (done) done(finished);
    }
  };
  const unsigned n = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(count)));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

std::vector<RunResult> run_all(const std::vector<const Model*>& models, unsigned threads, RunOptions options) {
  std::vector<RunResult> results(models.size());
  parallel_for(models.size(), threads, [&](std::size_t i) { results[i] = run(*models[i], options); });
  return results;
}

}  // namespace labrador::studies
