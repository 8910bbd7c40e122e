// simulation/run.hpp — a whole run: step to standstill or a limit, record, add up.
#pragma once

#include <optional>
#include <string>

#include "simulation/model.hpp"
#include "simulation/recorder.hpp"
#include "simulation/state.hpp"
#include "simulation/statistics.hpp"

namespace labrador {

enum class EndReason { standstill, time_limit, distance_limit, non_finite };

struct RunResult {
  EndReason reason = EndReason::standstill;
  std::string failure;  // for non_finite: time, wheelset and quantity
  State final_state;
  RunStatistics statistics;
  std::optional<Recorder> recording;
};

struct RunOptions {
  bool record = true;  // keep the time series in memory
};

RunResult run(const Model& m, RunOptions options = {});

const char* end_reason_name(EndReason r) noexcept;

// Stopping distance: the leading wheelset's travel over the run [m].
[[nodiscard]] inline double stopping_distance(const Model& m, const RunResult& r) noexcept {
  return r.final_state.position - m.initial_position;
}

}  // namespace labrador
