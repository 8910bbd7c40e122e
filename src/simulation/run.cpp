#include "simulation/run.hpp"

#include <cmath>
#include <sstream>

#include "simulation/step.hpp"

namespace labrador {

RunResult run(const Model& m, const RunOptions& options) {
  RunResult r;
  State s = initial_state(m);
  StepOutputs out = make_step_outputs(m);
  r.statistics = make_statistics(m, s);
  r.events.reserve(expected_event_count(m));
  EventDetector events(m, s);
  if (options.record) {
    r.recording.emplace(m);
    initial_outputs(m, s, out);
  }
  const auto sample = [&] {
    if (r.recording) r.recording->sample(m, s, out);
    if (options.observer) options.observer(run_progress(m, s));
  };
  sample();

  // Samples fall on multiples of the output interval, counted in steps so
  // that no rounding drift accumulates.
  const auto steps_per_sample = static_cast<std::uint64_t>(std::llround(m.output_interval / m.time_step));
  const double distance_end = m.initial_position + m.distance_limit;
  for (;;) {
    if (options.stop.stop_requested()) {
      r.reason = EndReason::cancelled;
      break;
    }
    const StepResult result = step(m, s, out);
    if (result.status == StepStatus::non_finite) {
      std::ostringstream msg;
      msg << "the run became non-finite at t = " << s.time << " s: " << result.quantity;
      if (result.wheelset != static_cast<std::size_t>(-1)) msg << " of wheelset " << result.wheelset + 1;
      r.reason = EndReason::non_finite;
      r.failure = msg.str();
      break;
    }
    statistics_update(m, s, out, result.step_fraction * m.time_step, r.statistics);
    const bool stopped = result.status == StepStatus::standstill;
    events.update(m, s, out, stopped, r.events);
    const bool out_of_time = s.time >= m.time_limit - 0.5 * m.time_step;
    const bool out_of_track = s.position >= distance_end;
    if (stopped || out_of_time || out_of_track || s.step_count % steps_per_sample == 0) sample();
    if (stopped) {
      r.reason = EndReason::standstill;
      break;
    }
    if (out_of_time || out_of_track) {
      r.reason = out_of_time ? EndReason::time_limit : EndReason::distance_limit;
      break;
    }
  }
  r.final_state = std::move(s);
  return r;
}

const char* end_reason_name(EndReason r) noexcept {
  switch (r) {
    case EndReason::standstill: return "standstill";
    case EndReason::time_limit: return "time_limit";
    case EndReason::distance_limit: return "distance_limit";
    case EndReason::non_finite: return "non_finite";
    case EndReason::cancelled: return "cancelled";
  }
  return "unknown";
}

}  // namespace labrador
