// simulation/run.hpp — a whole run: step to standstill or a limit, record, add up.
#pragma once

#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "simulation/events.hpp"
#include "simulation/model.hpp"
#include "simulation/progress.hpp"
#include "simulation/recorder.hpp"
#include "simulation/state.hpp"
#include "simulation/statistics.hpp"

namespace labrador {

enum class EndReason { standstill, time_limit, distance_limit, non_finite, cancelled };

struct RunResult {
  EndReason reason = EndReason::standstill;
  std::string failure;  // for non_finite: time, wheelset and quantity; for cancelled: a failed WSP plug-in, if one was
  State final_state;
  RunStatistics statistics;
  std::vector<RunEvent> events;  // in time order
  std::optional<Recorder> recording;
};

struct RunOptions {
  // `run(m, {false})`: a run without a time series, the common spelling.
  RunOptions(bool record_series = true) : record(record_series) {}

  bool record = true;  // keep the time series in memory
  // Called at each output sample, t = 0 and the last step included, whether
  // or not the run is recorded: at the output interval, never per step.
  std::function<void(const RunProgress&)> observer;
  // Checked before each step (an atomic load): a stop requested from another
  // thread or from the observer ends the run there with EndReason::cancelled.
  std::stop_token stop;
};

RunResult run(const Model& m, const RunOptions& options = {});

const char* end_reason_name(EndReason r) noexcept;

// Stopping distance: the leading wheelset's travel over the run [m].
[[nodiscard]] inline double stopping_distance(const Model& m, const RunResult& r) noexcept {
  return r.final_state.position - m.initial_position;
}

}  // namespace labrador
