// studies/batch.hpp — many runs on all cores.
//
// One compiled Model per scenario, each run in its own State on a worker
// thread; results come back in input order, so a batch gives exactly what
// the same runs give one at a time (runs share nothing mutable).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "simulation/model.hpp"
#include "simulation/run.hpp"

namespace labrador::studies {

// For processes that run many stops: keep freed heap memory for the next
// run rather than returning it to the OS (glibc trims above 128 KiB by
// default), so time series are not page-faulted in afresh for every run.
void keep_freed_memory() noexcept;

// Threads to use when none is asked for: every core the machine reports.
unsigned default_threads() noexcept;

// Calls job(i) for i in [0, count) on up to `threads` workers; `done`, if
// given, is called (serialised) after each job with the number finished.
// The first exception a job throws is rethrown after all workers stop.
void parallel_for(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& job,
                  const std::function<void(std::size_t finished)>& done = {});

// Runs every model (results in the same order).
std::vector<RunResult> run_all(const std::vector<const Model*>& models, unsigned threads, RunOptions options = {});

}  // namespace labrador::studies
