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

// D is double for one wheelset, lanes::Lanes for four side by side
// (wheelset/lanes.hpp); `locked` is then a lane mask.
template <class D>
struct BasicWheelStep {
  D angular_speed{};         // ω at the end of the step [rad/s]
  D creepage{};              // s = (V − ωR)/max(V, V_min) [1]
  D wheel_rail_force{};      // n·F, the wheelset's braking force on the train [N]
  D friction_coefficient{};  // μ(w) of eq. (8)
  D brake_torque{};          // torque actually transmitted by the brakes [N·m]
  lanes::MaskOf<D> locked{};
};
using WheelStep = BasicWheelStep<double>;

// Everything wheel_update needs of one wheelset (or lanes of them) and its step.
template <class D>
struct WheelLanes {
  D radius{};               // R [m]
  D inertia{};              // J [kg·m²]
  D min_reference_speed{};  // V_min [m/s]
  PolachTerms<D> polach;    // of its contact at the wheel load Q
  D train_speed{};          // V, held over the step [m/s]
  D angular_speed{};        // ω at the start of the step [rad/s]
  D brake_torque{};         // T_b ≥ 0 [N·m]
  D creepage_guess{};       // the predictor's creepage [1]
};

// The Newton iteration stops once a step moves the creepage by less than
// this: the reference numerics' 1e-4, and the default (fast) numerics' —
// the same for now: 1e-3 saved 2 % of a step's instructions and moved the
// slide time of emu4-low-adhesion-blending by 1.3 %, outside the accuracy
// guard's 1 % (docs/model.md §Numerics, docs/performance.md).
inline constexpr double reference_creepage_tolerance = 1e-4;
inline constexpr double fast_creepage_tolerance = 1e-4;

// Advances ω over dt with backward Euler at train speed V (held over the
// step). The iteration starts where the creepage is `creepage_guess` and
// stops once a Newton step changes the creepage by less than
// `creepage_tolerance`, taking that step with the force corrected to first
// order. Inline (below): it is the per-wheelset kernel of every step.
[[nodiscard]] WheelStep wheel_update(const WheelParams& p, const WheelContact& c, double train_speed,
                                     double angular_speed, double brake_torque, double dt, double creepage_guess,
                                     double creepage_tolerance = reference_creepage_tolerance) noexcept;

// The same for lanes of wheelsets in lockstep (or one, D = double): the
// iteration goes on while any lane needs it, and a lane that has converged
// keeps its values, so each lane ends where the scalar form does, to the
// last bit. `contacts` wheel–rail contacts per wheelset, the same in every lane.
template <class D>
[[nodiscard]] BasicWheelStep<D> wheel_update(const WheelLanes<D>& w, int contacts, PolachKernel kernel, double dt,
                                             double creepage_tolerance = reference_creepage_tolerance) noexcept;

// The residual of the backward-Euler equation and its slope at one ω.
template <class D>
struct WheelResidual {
  D g{};   // g(ω)
  D dg{};  // ∂g/∂ω
  D creepage{};
  BasicCreepForce<D> creep;
};

template <class D>
[[nodiscard, gnu::always_inline]] inline WheelResidual<D> select(lanes::MaskOf<D> m, const WheelResidual<D>& a,
                                                                 const WheelResidual<D>& b) noexcept {
  using lanes::select;
  return {select(m, a.g, b.g),
          select(m, a.dg, b.dg),
          select(m, a.creepage, b.creepage),
          {select(m, a.creep.force, b.creep.force), select(m, a.creep.dforce_dcreepage, b.creep.dforce_dcreepage),
           select(m, a.creep.friction_coefficient, b.creep.friction_coefficient)}};
}

template <class D>
[[gnu::always_inline]] inline BasicWheelStep<D> wheel_update(const WheelLanes<D>& w, int contacts, PolachKernel kernel,
                                                             double dt, double creepage_tolerance) noexcept {
  using lanes::any;
  using lanes::broadcast;
  using lanes::invert;
  using lanes::select;
  using M = lanes::MaskOf<D>;
  const D R = w.radius;
  const D train_speed = w.train_speed;
  const D angular_speed = w.angular_speed;
  const D brake_torque = w.brake_torque;
  const double n = static_cast<double>(contacts);
  const D v_ref = lanes::max(train_speed, w.min_reference_speed);
  // One division for the step: the creepage and its derivatives are products with it.
  const D per_v_ref = 1.0 / v_ref;
  const D inertia_rate = w.inertia / dt;

  const auto residual = [&](D omega) __attribute__((always_inline)) {
    WheelResidual<D> r;
    r.creepage = (train_speed - omega * R) * per_v_ref;
    r.creep = polach_creep_force(w.polach, r.creepage, v_ref, kernel);
    r.g = inertia_rate * (omega - angular_speed) + brake_torque - n * r.creep.force * R;
    // ∂s/∂ω = −R/V_ref, so −n·R·∂F/∂ω = n·R²/V_ref·∂F/∂s.
    r.dg = inertia_rate + n * R * R * per_v_ref * r.creep.dforce_dcreepage;
    return r;
  };

  // The brake holds the wheel if it can absorb the creep torque and the
  // remaining angular momentum at ω = 0, i.e. g(0) ≥ 0. Since F(s(0)) ≥ 0,
  // that needs T_b > J·ω₀/Δt: only then is g(0) worth evaluating.
  const D zero = broadcast<D>(0.0);
  const M may_hold = brake_torque > inertia_rate * angular_speed;
  M locked{};
  WheelResidual<D> at_rest;
  if (any(may_hold)) {
    at_rest = residual(zero);
    locked = may_hold & (at_rest.g >= 0.0);
  }

  // g(0) < 0 ≤ g(hi): at hi the wheel rolls at least freely, F ≤ 0.
  D omega = zero;
  D creepage = zero;
  D force = zero;
  WheelResidual<D> r;
  if (any(invert(locked))) {
    D lo = zero;
    const D per_R = 1.0 / R;
    D hi = lanes::max(angular_speed, train_speed * per_R);
    omega = lanes::clamp((train_speed - w.creepage_guess * v_ref) * per_R, lo, hi);
    r = residual(omega);
    creepage = r.creepage;
    force = r.creep.force;
    M active = invert(locked) & (r.g != 0.0);
    for (int iteration = 0; iteration < 100 && any(active); ++iteration) {
      // Selects, not a branch: the sign of g is as likely as not and known late.
      const M below = r.g < 0.0;
      lo = select(active & below, omega, lo);
      hi = select(active & invert(below), omega, hi);
      const M rising = r.dg > 0.0;
      const D newton_step = select(rising, -r.g / select(rising, r.dg, broadcast<D>(1.0)), zero);
      const D newton = omega + newton_step;
      const M in_bracket = rising & (newton > lo) & (newton < hi);
      // Converged when the last Newton step moves the creepage by less than
      // the tolerance: take it, with F corrected to first order — at 1e-4 its
      // error ½F''Δs² is below 1 N (F'' ≲ 2e8 N below the peak) — and the
      // torque balance holds to that order too. From the predictor one
      // evaluation usually suffices.
      const D creepage_step = -R * per_v_ref * newton_step;
      const M converged = active & in_bracket & (lanes::abs(creepage_step) <= creepage_tolerance);
      omega = select(converged, newton, omega);
      creepage = select(converged, creepage + creepage_step, creepage);
      force = select(converged, force + r.creep.dforce_dcreepage * creepage_step, force);
      active = active & invert(converged);
      if (!any(active)) break;
      // Newton where it stays inside the bracket; otherwise bisect.
      omega = select(active, select(in_bracket, newton, 0.5 * (lo + hi)), omega);
      r = select(active, residual(omega), r);
      creepage = select(active, r.creepage, creepage);
      force = select(active, r.creep.force, force);
      active = active & invert(hi - lo <= 1e-12 * lanes::max(hi, broadcast<D>(1.0))) & (r.g != 0.0);
    }
  }

  BasicWheelStep<D> out;
  out.locked = locked;
  out.angular_speed = select(locked, zero, omega);
  out.creepage = select(locked, at_rest.creepage, creepage);
  out.wheel_rail_force = select(locked, n * at_rest.creep.force, n * force);
  out.friction_coefficient = select(locked, at_rest.creep.friction_coefficient, r.creep.friction_coefficient);
  out.brake_torque = select(locked, n * at_rest.creep.force * R + inertia_rate * angular_speed, brake_torque);
  return out;
}

inline WheelStep wheel_update(const WheelParams& p, const WheelContact& c, double train_speed, double angular_speed,
                              double brake_torque, double dt, double creepage_guess,
                              double creepage_tolerance) noexcept {
  const WheelLanes<double> w{p.radius,    p.inertia,     c.min_reference_speed, polach_terms(*c.condition, c.scale),
                             train_speed, angular_speed, brake_torque,          creepage_guess};
  return wheel_update(w, c.contacts, c.kernel, dt, creepage_tolerance);
}

}  // namespace labrador
