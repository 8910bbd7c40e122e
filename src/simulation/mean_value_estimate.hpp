// simulation/mean_value_estimate.hpp — the EN 14531-1 mean-value estimate of
// a stopping distance, the paper's reference in §4 / Fig. 9.
//
// s = v0·t_e + v0²/(2·a_e): the train runs at v0 for the equivalent response
// time t_e = t_a + t_b/2 (t_a: delay until the brake force reaches 10 % of its
// final value, t_b: build-up from 10 % to 90 %; docs/sources.md §6 [E]), then
// stops at the demanded deceleration a_e. For the dead time t_d and first-order
// lag τ of the pneumatic model (§2.7), t_a = t_d + τ·ln(10/9) and t_b = τ·ln 9.
// It leaves out the Davis drag, the gradient and the adhesion: a dry-rail
// estimate to set beside the simulation, not a prediction on low adhesion.
#pragma once

#include "simulation/model.hpp"
#include "simulation/scenario.hpp"

namespace labrador {

struct MeanValueEstimate {
  double response_time = 0.0;      // t_e [s]
  double deceleration = 0.0;       // a_e: the demand at the start [m/s²]
  double stopping_distance = 0.0;  // [m]
};

// From the leading vehicle's friction brake, the demand at the start and
// the initial speed.
[[nodiscard]] MeanValueEstimate en14531_mean_value(const Scenario& scenario, const Model& model) noexcept;

}  // namespace labrador
