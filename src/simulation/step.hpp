// simulation/step.hpp — one fixed time step of the whole train.
//
// The stages follow the paper's data flow (Figs. 2–3), in step.cpp's order;
// each is a function there, calling the modules named:
//   §2.1 environment: brake demand at (t, x) (§3.5); gradient at each vehicle
//        centre (eq. 4); incoming adhesion at each wheelset (adhesion map)
//   §3.6 WSP: each vehicle's reference speed; each channel's sample (wsp.hpp)
//   §2.3 vehicle: wheel loads, static or load transfer (load_transfer.hpp)
//   §2.2 train: demand allocated to vehicles, by mass or compensating WSP
//   §3.8 blending: dynamic / friction demand per wheelset (blending.hpp)
//   per wheelset: §2.8 sander (sander.hpp); §2.7 dead time and WSP release;
//        §2.4 wheelset_step: brakes → wheel + contact patch (backward Euler
//        on ω) → temperature rise, one at a time or 4 side by side
//        (wheelset/lanes.hpp)
//   §2.2 train: drag (eq. 12), gradient force (eq. 13), eq. (5) for ẍ; ẋ and x
//   §2.1 item 4: what each wheelset leaves behind, into the adhesion map
// The wheels see the train speed at the start of the step and the train sees
// the wheel–rail forces at its end (a one-step lag of the slow train state,
// first order in Δt — see docs/model.md §numerics).
#pragma once

#include <cstddef>

#include "simulation/external_inputs.hpp"
#include "simulation/model.hpp"
#include "simulation/state.hpp"

namespace labrador {

enum class StepStatus {
  running,     // advanced by a full step
  standstill,  // ẋ reached 0 within the step; state is at the stopping point
  non_finite,  // a quantity became NaN or infinite; see StepResult
};

struct StepResult {
  StepStatus status = StepStatus::running;
  double step_fraction = 1.0;  // part of Δt that was used (< 1 at standstill)
  // For non_finite: the offending quantity and wheelset (npos for train-level).
  const char* quantity = nullptr;
  std::size_t wheelset = static_cast<std::size_t>(-1);
};

// What the outputs are before the first step (t = 0): the environment
// layer's inputs (demand, gradients, incoming adhesion) and the wheel loads.
void initial_outputs(const Model& m, const State& s, StepOutputs& out) noexcept;

// Advances `s` by m.time_step, honouring the overrides in `in`
// (external_inputs.hpp). Allocates nothing; noexcept.
StepResult step(const Model& m, const ExternalInputs& in, State& s, StepOutputs& out) noexcept;

// The model's own controllers throughout: no external inputs.
inline StepResult step(const Model& m, State& s, StepOutputs& out) noexcept {
  static const ExternalInputs none;
  return step(m, none, s, out);
}

}  // namespace labrador
