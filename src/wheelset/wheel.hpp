// wheelset/wheel.hpp — Wheel module, paper §2.9 and eq. (6).
//
// Rotational dynamics of one wheelset, J·ω̇ = n·F(s)·R − T_b, with n = 2
// wheel–rail contacts, F the creep force of one contact (contact patch
// module) and T_b ≥ 0 the total brake torque (friction + dynamic).
//
// Why implicit: the wheel is stiff — its time constant J·V/(n·R²·∂F/∂s) is a
// few milliseconds at speed and vanishes as V → 0 — so ω is advanced by
// backward Euler, solving the scalar equation
//   g(ω) = J(ω − ω₀)/Δt + T_b − n·F(s(ω))·R = 0
// with a bracketed Newton iteration (bisection fallback); from a good
// starting point one evaluation of the creep force usually suffices. Backward Euler is
// L-stable, so the step need not resolve the wheel's time constant, and J = 0
// (the quasi-static limit) is the same equation.
//
// Why a locked state: a brake torque opposes rotation but can never turn the
// wheel backwards. If g(0) ≥ 0 the brake can hold the wheel: ω = 0 and the
// torque actually transmitted is the static value n·F·R + J·ω₀/Δt ≤ T_b. As
// soon as the creep force can overcome the brake the wheel turns again.
//
// Regularisation (V → 0): creepage s = (V − ωR)/max(V, V_min), so s stays
// finite at standstill; the slip velocity |V − ωR| is unaffected for V ≥ V_min.
#pragma once

#include "core/fields.hpp"
#include "wheelset/contact_patch.hpp"

namespace labrador {

struct WheelParams {
  bool operator==(const WheelParams&) const = default;
  double radius = 0.42;    // rolling radius R [m]
  double inertia = 90.0;   // J, wheelset with discs and gears [kg·m²]
};

template <class V>
void visit(V& v, WheelParams& p) {
  v.quantity(p.radius, {"radius", Dimension::length, "Wheel rolling radius R", "estimate: 0.84 m new wheels (physics.md §4)"},
             between(0.2, 0.7, "rail wheels are 0.4-1.25 m in diameter"));
  v.quantity(p.inertia, {"inertia", Dimension::moment_of_inertia, "Wheelset rotational inertia J (eq. 6)",
                         "estimate (physics.md §4.5)"},
             between(0.0, 2000.0, "a wheelset with discs and gearing has 50-500 kg·m²"));
}

// What the wheel sees of one contact during a step.
struct WheelContact {
  const AdhesionCondition* condition = nullptr;
  const ContactGeometry* geometry = nullptr;
  double shear_modulus = 8.4e10;  // G [Pa]
  double wheel_load = 0.0;        // Q of one wheel [N]
  int contacts = 2;               // wheel–rail contacts per wheelset
  double min_reference_speed = 0.01;  // V_min of the creepage regularisation [m/s]
};

struct WheelStep {
  double angular_speed = 0.0;    // ω at the end of the step [rad/s]
  double creepage = 0.0;         // s = (V − ωR)/max(V, V_min) [1]
  double wheel_rail_force = 0.0; // n·F, the wheelset's braking force on the train [N]
  double friction_coefficient = 0.0;  // μ(w) of eq. (8)
  double brake_torque = 0.0;     // torque actually transmitted by the brakes [N·m]
  bool locked = false;
};

// Advances ω over dt with backward Euler at train speed V (held over the
// step). The iteration starts where the creepage is `creepage_guess` and
// stops once a Newton step changes the creepage by less than 1e-4, taking
// that step with the force corrected to first order.
[[nodiscard]] WheelStep wheel_update(const WheelParams& p, const WheelContact& c, double train_speed,
                                     double angular_speed, double brake_torque, double dt,
                                     double creepage_guess) noexcept;

}  // namespace labrador
