// simulation/simulation.hpp — a run advanced a step at a time.
//
// Simulation holds what run() keeps between steps — state, outputs, recorder,
// statistics, events — and advances them with the same step() and the same
// end conditions, so run() is `while (!finished()) step();` over it and a run
// stepped from outside (labrador.Simulation in Python) is the same run. Between
// steps the caller may read state() and outputs() and set inputs(): the
// overrides of external_inputs.hpp that a controller of its own gives in place
// of the driver's demand, the WSP or the sander request.
#pragma once

#include <cstdint>

#include "simulation/events.hpp"
#include "simulation/external_inputs.hpp"
#include "simulation/run.hpp"

namespace labrador {

class Simulation {
 public:
  // `m` must outlive the Simulation.
  explicit Simulation(const Model& m, const RunOptions& options = {});

  // One step of m.time_step (less at standstill), then the end conditions of
  // run(); false once the run has ended (then step() does nothing).
  bool step();
  // Steps until t ≥ time or x ≥ position (within half a step), or the end.
  void run_until(double time, double position);
  // Ends the run here, with EndReason::cancelled.
  void cancel() noexcept;

  [[nodiscard]] bool finished() const noexcept { return finished_; }
  [[nodiscard]] const Model& model() const noexcept { return m_; }
  [[nodiscard]] const State& state() const noexcept { return r_.final_state; }
  [[nodiscard]] const StepOutputs& outputs() const noexcept { return out_; }
  // Sized on first use (make_external_inputs): a run nobody steers keeps
  // them empty, and step() then skips the per-wheelset checks of overrides.
  [[nodiscard]] ExternalInputs& inputs();
  // The run so far: its final_state is the current state, and its reason
  // `cancelled` until the run ends.
  [[nodiscard]] const RunResult& progress() const noexcept { return r_; }
  [[nodiscard]] RunResult result() && { return std::move(r_); }

 private:
  void sample();
  // A WSP plug-in's call failed (wheelset/wsp_plugin.hpp): the run ends
  // there, cancelled, with its message as the failure.
  bool plugin_failed();

  const Model& m_;
  RunOptions options_;
  RunResult r_;
  StepOutputs out_;
  ExternalInputs inputs_;
  EventDetector events_;
  // Samples fall on multiples of the output interval, counted in steps so
  // that no rounding drift accumulates, and counted down so that a step
  // costs no division.
  std::uint64_t steps_per_sample_;
  std::uint64_t steps_to_sample_;
  double time_end_;  // the time limit, less half a step
  double distance_end_;
  bool finished_ = false;
};

}  // namespace labrador
