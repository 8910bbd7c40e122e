// simulation/statistics.hpp — what a run adds up: energy and wheel slide.
//
// Energy: the work of each force is the trapezoidal integral of its
// instantaneous power at the step ends, independent of the update scheme, so
// the balance ½Mẋ0² + ½ΣJθ̇0² = final kinetic energy + Σ work closes only as
// well as the integration is accurate (checked in tests to 0.5 %).
#pragma once

#include <cstddef>
#include <vector>

#include "simulation/model.hpp"
#include "simulation/state.hpp"

namespace labrador {

struct EnergyPowers {
  double friction_brake = 0.0;  // Σ T_f·θ̇
  double dynamic_brake = 0.0;   // Σ T_d·θ̇
  double drag = 0.0;            // F_w·ẋ
  double gradient = 0.0;        // Σ F_grad·ẋ (energy into height)
  double slip = 0.0;            // Σ F·(ẋ − θ̇R), dissipated in the contacts
};

struct EnergyLedger {
  double initial_kinetic = 0.0;  // ½Mẋ0² + ½ΣJθ̇0² [J]
  EnergyPowers work;             // accumulated [J]
  EnergyPowers power;            // at the last step end [W]
};

struct WheelsetStatistics {
  double max_creepage = 0.0;          // max |s|
  double slide_time = 0.0;            // time with |s| > slide_creepage [s]
  double slide_distance = 0.0;        // train distance run while sliding [m]
  double locked_time = 0.0;           // time held at θ̇ = 0 [s]
  double longest_lock = 0.0;          // longest continuous time held at θ̇ = 0 [s]
  double current_lock = 0.0;          // the lock in progress [s]
  double max_temperature_rise = 0.0;  // max θ_w above the rail [K]
  double slide_energy = 0.0;          // ∫F·(ẋ − θ̇R) dt while sliding [J]
  double austenitising_time = 0.0;    // time the contact was above the austenitising temperature [s]
};

struct RunStatistics {
  EnergyLedger energy;
  std::vector<WheelsetStatistics> wheelsets;
};

double kinetic_energy(const Model& m, const State& s) noexcept;
// Initial kinetic energy − final kinetic energy − Σ work [J]: 0 for an exact integration.
double energy_balance_residual(const Model& m, const State& final_state, const RunStatistics& r) noexcept;
RunStatistics make_statistics(const Model& m, const State& initial);
// After a step of length h that produced `o` and left the state at `s`.
void statistics_update(const Model& m, const State& s, const StepOutputs& o, double h, RunStatistics& r) noexcept;

}  // namespace labrador
