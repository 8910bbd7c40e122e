#include "simulation/simulation.hpp"

#include <cmath>
#include <sstream>

#include "simulation/step.hpp"

namespace labrador {
namespace {

RunResult start(const Model& m) {
  RunResult r;
  r.reason = EndReason::cancelled;
  r.final_state = initial_state(m);
  r.statistics = make_statistics(m, r.final_state);
  r.events.reserve(expected_event_count(m));
  return r;
}

}  // namespace

Simulation::Simulation(const Model& m, const RunOptions& options)
    : m_(m),
      options_(options),
      r_(start(m)),
      out_(make_step_outputs(m)),
      events_(m, r_.final_state),
      steps_per_sample_(static_cast<std::uint64_t>(std::llround(m.output_interval / m.time_step))),
      steps_to_sample_(steps_per_sample_),
      time_end_(m.time_limit - 0.5 * m.time_step),
      distance_end_(m.initial_position + m.distance_limit) {
  if (options_.record) {
    r_.recording.emplace(m);
    initial_outputs(m, r_.final_state, out_);
  }
  sample();
  plugin_failed();  // a plug-in channel's create() refused
}

void Simulation::sample() {
  if (r_.recording) r_.recording->sample(m_, r_.final_state, out_);
  if (options_.observer) options_.observer(run_progress(m_, r_.final_state));
}

bool Simulation::step() {
  if (finished_) return false;
  if (options_.stop.stop_requested()) {
    cancel();
    return false;
  }
  State& s = r_.final_state;
  const StepResult result = labrador::step(m_, inputs_, s, out_);
  if (plugin_failed()) return false;
  if (result.status == StepStatus::non_finite) {
    std::ostringstream msg;
    msg << "the run became non-finite at t = " << s.time << " s: " << result.quantity;
    if (result.wheelset != static_cast<std::size_t>(-1)) msg << " of wheelset " << result.wheelset + 1;
    r_.reason = EndReason::non_finite;
    r_.failure = msg.str();
    finished_ = true;
    return false;
  }
  statistics_update(m_, s, out_, result.step_fraction * m_.time_step, r_.statistics);
  const bool stopped = result.status == StepStatus::standstill;
  events_.update(m_, s, out_, stopped, r_.events);
  const bool out_of_time = s.time >= time_end_;
  const bool out_of_track = s.position >= distance_end_;
  const bool on_sample = --steps_to_sample_ == 0;
  if (on_sample) steps_to_sample_ = steps_per_sample_;
  if (stopped || out_of_time || out_of_track || on_sample) sample();
  if (stopped) {
    r_.reason = EndReason::standstill;
  } else if (out_of_time || out_of_track) {
    r_.reason = out_of_time ? EndReason::time_limit : EndReason::distance_limit;
  } else {
    return true;
  }
  finished_ = true;
  return false;
}

ExternalInputs& Simulation::inputs() {
  if (inputs_.wsp_release.size() != m_.wheelsets.size()) inputs_ = make_external_inputs(m_);
  return inputs_;
}

void Simulation::run_until(double time, double position) {
  const double half_step = 0.5 * m_.time_step;
  while (r_.final_state.time < time - half_step && r_.final_state.position < position && step()) {}
}

bool Simulation::plugin_failed() {
  if (!r_.final_state.wsp_plugins.failed()) return false;
  r_.reason = EndReason::cancelled;
  r_.failure = r_.final_state.wsp_plugins.failure();
  finished_ = true;
  return true;
}

void Simulation::cancel() noexcept {
  if (finished_) return;
  r_.reason = EndReason::cancelled;
  finished_ = true;
}

}  // namespace labrador
