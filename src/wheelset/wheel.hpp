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

#include <algorithm>
#include <cmath>

#include "core/fields.hpp"
#include "wheelset/contact_patch.hpp"

namespace labrador {

struct WheelParams {
  bool operator==(const WheelParams&) const = default;
  double radius = 0.42;   // rolling radius R [m]
  double inertia = 90.0;  // J, wheelset with discs and gears [kg·m²]
};

template <class V>
void visit(V& v, WheelParams& p) {
  v.quantity(
      p.radius,
      {"radius", Dimension::length, "Wheel rolling radius R", "estimate: 0.84 m new wheels (docs/sources.md §4)"},
      between(0.2, 0.7, "rail wheels are 0.4-1.25 m in diameter"));
  v.quantity(p.inertia,
             {"inertia", Dimension::moment_of_inertia, "Wheelset rotational inertia J (eq. 6)",
              "estimate (docs/sources.md §4.5)"},
             between(0.0, 2000.0, "a wheelset with discs and gearing has 50-500 kg·m²"));
}

// What the wheel sees of one contact during a step.
struct WheelContact {
  const AdhesionCondition* condition = nullptr;
  PolachScale scale;                              // of its geometry and the wheel load Q of one wheel
  int contacts = 2;                               // wheel–rail contacts per wheelset
  double min_reference_speed = 0.01;              // V_min of the creepage regularisation [m/s]
  PolachKernel kernel = PolachKernel::reference;  // exp and atan of eqs. (8)–(9): bounded or the C library's
};

struct WheelStep {
  double angular_speed = 0.0;         // ω at the end of the step [rad/s]
  double creepage = 0.0;              // s = (V − ωR)/max(V, V_min) [1]
  double wheel_rail_force = 0.0;      // n·F, the wheelset's braking force on the train [N]
  double friction_coefficient = 0.0;  // μ(w) of eq. (8)
  double brake_torque = 0.0;          // torque actually transmitted by the brakes [N·m]
  bool locked = false;
};

// Advances ω over dt with backward Euler at train speed V (held over the
// step). The iteration starts where the creepage is `creepage_guess` and
// stops once a Newton step changes the creepage by less than 1e-4, taking
// that step with the force corrected to first order. Inline (below): it is
// the per-wheelset kernel of every step.
[[nodiscard]] WheelStep wheel_update(const WheelParams& p, const WheelContact& c, double train_speed,
                                     double angular_speed, double brake_torque, double dt,
                                     double creepage_guess) noexcept;

// The residual of the backward-Euler equation and its slope at one ω.
struct WheelResidual {
  double g = 0.0;   // g(ω)
  double dg = 0.0;  // ∂g/∂ω
  double creepage = 0.0;
  CreepForce creep;
};

inline WheelStep wheel_update(const WheelParams& p, const WheelContact& c, double train_speed, double angular_speed,
                              double brake_torque, double dt, double creepage_guess) noexcept {
  const double R = p.radius;
  const double n = static_cast<double>(c.contacts);
  const double v_ref = std::max(train_speed, c.min_reference_speed);
  // One division for the step: the creepage and its derivatives are products with it.
  const double per_v_ref = 1.0 / v_ref;
  const double inertia_rate = p.inertia / dt;

  const auto residual = [&](double omega) {
    WheelResidual r;
    r.creepage = (train_speed - omega * R) * per_v_ref;
    r.creep = polach_creep_force(*c.condition, c.scale, r.creepage, v_ref, c.kernel);
    r.g = inertia_rate * (omega - angular_speed) + brake_torque - n * r.creep.force * R;
    // ∂s/∂ω = −R/V_ref, so −n·R·∂F/∂ω = n·R²/V_ref·∂F/∂s.
    r.dg = inertia_rate + n * R * R * per_v_ref * r.creep.dforce_dcreepage;
    return r;
  };

  WheelStep out;
  // The brake holds the wheel if it can absorb the creep torque and the
  // remaining angular momentum at ω = 0, i.e. g(0) ≥ 0. Since F(s(0)) ≥ 0,
  // that needs T_b > J·ω₀/Δt: only then is g(0) worth evaluating.
  const WheelResidual at_rest =
      brake_torque > inertia_rate * angular_speed ? residual(0.0) : WheelResidual{-1.0, 0.0, 0.0, {}};
  if (at_rest.g >= 0.0) {
    out.locked = true;
    out.angular_speed = 0.0;
    out.creepage = at_rest.creepage;
    out.wheel_rail_force = n * at_rest.creep.force;
    out.friction_coefficient = at_rest.creep.friction_coefficient;
    out.brake_torque = n * at_rest.creep.force * R + inertia_rate * angular_speed;
    return out;
  }

  // g(0) < 0 ≤ g(hi): at hi the wheel rolls at least freely, F ≤ 0.
  double lo = 0.0;
  const double per_R = 1.0 / R;
  double hi = std::max(angular_speed, train_speed * per_R);
  double omega = std::clamp((train_speed - creepage_guess * v_ref) * per_R, lo, hi);
  WheelResidual r = residual(omega);
  double creepage = r.creepage;
  double force = r.creep.force;
  for (int iteration = 0; iteration < 100 && r.g != 0.0; ++iteration) {
    // Selects, not a branch: the sign of g is as likely as not and known late.
    const bool below = r.g < 0.0;
    lo = below ? omega : lo;
    hi = below ? hi : omega;
    const double newton_step = r.dg > 0.0 ? -r.g / r.dg : 0.0;
    const double newton = omega + newton_step;
    const bool in_bracket = r.dg > 0.0 && newton > lo && newton < hi;
    // Converged when the last Newton step moves the creepage by less than
    // 1e-4: take it, with F corrected to first order — its error ½F''Δs² is
    // below 1 N (F'' ≲ 2e8 N below the peak) — and the torque balance holds
    // to that order too. From the predictor one evaluation usually suffices.
    const double creepage_step = -R * per_v_ref * newton_step;
    if (in_bracket && std::abs(creepage_step) <= 1e-4) {
      omega = newton;
      creepage += creepage_step;
      force += r.creep.dforce_dcreepage * creepage_step;
      break;
    }
    // Newton where it stays inside the bracket; otherwise bisect.
    omega = in_bracket ? newton : 0.5 * (lo + hi);
    r = residual(omega);
    creepage = r.creepage;
    force = r.creep.force;
    if (hi - lo <= 1e-12 * std::max(hi, 1.0)) break;
  }

  out.angular_speed = omega;
  out.creepage = creepage;
  out.wheel_rail_force = n * force;
  out.friction_coefficient = r.creep.friction_coefficient;
  out.brake_torque = brake_torque;
  return out;
}

}  // namespace labrador
