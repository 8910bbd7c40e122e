// simulation/progress.hpp — how far a run has come, for an observer that
// shows progress (the CLI's progress line, later the workbench).
//
// The end of a run is not known until the train stops, so it is estimated
// from the run so far: the time to standstill at the mean deceleration so far,
// (v0 − v)/t, capped by the time limit and by the time to reach the distance
// limit at the present speed. Under a steady brake the estimate converges as
// the run goes on; while the brake is still building up it is late, so the
// progress it gives runs behind rather than ahead.
#pragma once

#include "simulation/model.hpp"
#include "simulation/state.hpp"

namespace labrador {

struct RunProgress {
  double time = 0.0;               // simulated [s]
  double position = 0.0;           // leading wheelset [m]
  double speed = 0.0;              // [m/s]
  double expected_end_time = 0.0;  // estimated simulated time at the end of the run [s]
  double fraction = 0.0;           // time / expected_end_time, in [0, 1]
};

[[nodiscard]] RunProgress run_progress(const Model& m, const State& s) noexcept;

}  // namespace labrador
