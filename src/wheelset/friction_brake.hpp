// wheelset/friction_brake.hpp — friction brake of the WSP & friction brake module, paper §2.7 item 3.
//
// The paper lumps the pneumatic system into delays. Here the brake-cylinder
// torque follows the demanded torque after a pure dead time (brake pipe /
// EP valve response) and then a first-order lag whose time constant differs
// between application and release. The dead time is a delay line of demand
// samples, one per time step (its length is fixed when the model is
// compiled); the lag is integrated exactly for a demand held over the step.
// WSP (§3.6) acts on the same cylinder: its release sets the target to 0.
#pragma once

#include <cmath>

#include "core/fields.hpp"
#include "wheelset/lanes.hpp"

namespace labrador {

struct FrictionBrakeParams {
  bool operator==(const FrictionBrakeParams&) const = default;
  double dead_time = 0.3;              // pure delay from demand to first cylinder response [s]
  double apply_time_constant = 0.6;    // first-order lag while the torque rises [s]
  double release_time_constant = 0.4;  // first-order lag while the torque falls [s]
};

template <class V>
void visit(V& v, FrictionBrakeParams& p) {
  constexpr std::string_view src = "estimate (EP brake; docs/sources.md §5, §6)";
  v.quantity(p.dead_time, {"dead_time", Dimension::time, "Pneumatic dead time before the cylinder responds", src},
             between(0.0, 10.0, "EP brakes respond in < 1 s, long freight air brakes in a few s"));
  v.quantity(p.apply_time_constant,
             {"apply_time_constant", Dimension::time, "First-order time constant of brake application", src},
             between(0.0, 20.0, "brake cylinders fill in 1-10 s even on long air-braked trains"));
  v.quantity(p.release_time_constant,
             {"release_time_constant", Dimension::time, "First-order time constant of brake release", src},
             between(0.0, 20.0, "brake cylinders vent in 1-10 s even on long air-braked trains"));
}

// The lag over one step of length dt: e^(−dt/τ) for application and release.
// The step is fixed, so a model computes these once.
struct FrictionBrakeDecay {
  bool operator==(const FrictionBrakeDecay&) const = default;
  double apply = 0.0;
  double release = 0.0;
};

[[nodiscard]] inline FrictionBrakeDecay friction_brake_decay(const FrictionBrakeParams& p, double dt) noexcept {
  const auto decay = [dt](double tau) { return tau > 0.0 ? std::exp(-dt / tau) : 0.0; };
  return {decay(p.apply_time_constant), decay(p.release_time_constant)};
}

// The lag's response over one step to a target held constant: exact
// solution of τ·Ṫ = T_target − T (τ = 0: instantaneous).
// D is double, or lanes::Lanes for four wheelsets (wheelset/lanes.hpp).
template <class D>
[[nodiscard, gnu::always_inline]] inline D friction_brake_lag(D apply, D release, D torque, D target) noexcept {
  return target + (torque - target) * lanes::select(target >= torque, apply, release);
}

[[nodiscard]] inline double friction_brake_lag(const FrictionBrakeDecay& d, double torque, double target) noexcept {
  return friction_brake_lag(d.apply, d.release, torque, target);
}

[[nodiscard]] inline double friction_brake_lag(const FrictionBrakeParams& p, double torque, double target,
                                               double dt) noexcept {
  return friction_brake_lag(friction_brake_decay(p, dt), torque, target);
}

}  // namespace labrador
