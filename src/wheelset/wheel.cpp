#include "wheelset/wheel.hpp"

#include <algorithm>
#include <cmath>

namespace labrador {
namespace {

struct Residual {
  double g = 0.0;       // g(ω)
  double dg = 0.0;      // ∂g/∂ω
  double creepage = 0.0;
  CreepForce creep;
};

}  // namespace

WheelStep wheel_update(const WheelParams& p, const WheelContact& c, double train_speed, double angular_speed,
                       double brake_torque, double dt, double creepage_guess) noexcept {
  const double R = p.radius;
  const double n = static_cast<double>(c.contacts);
  const double v_ref = std::max(train_speed, c.min_reference_speed);
  const double inertia_rate = p.inertia / dt;

  const auto residual = [&](double omega) {
    Residual r;
    r.creepage = (train_speed - omega * R) / v_ref;
    r.creep = polach_creep_force(*c.condition, *c.geometry, c.shear_modulus, c.wheel_load, r.creepage, v_ref);
    r.g = inertia_rate * (omega - angular_speed) + brake_torque - n * r.creep.force * R;
    // ∂s/∂ω = −R/V_ref, so −n·R·∂F/∂ω = n·R²/V_ref·∂F/∂s.
    r.dg = inertia_rate + n * R * R / v_ref * r.creep.dforce_dcreepage;
    return r;
  };

  WheelStep out;
  // The brake holds the wheel if it can absorb the creep torque and the
  // remaining angular momentum at ω = 0, i.e. g(0) ≥ 0. Since F(s(0)) ≥ 0,
  // that needs T_b > J·ω₀/Δt: only then is g(0) worth evaluating.
  const Residual at_rest = brake_torque > inertia_rate * angular_speed ? residual(0.0) : Residual{-1.0, 0.0, 0.0, {}};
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
  double hi = std::max(angular_speed, train_speed / R);
  double omega = std::clamp((train_speed - creepage_guess * v_ref) / R, lo, hi);
  Residual r = residual(omega);
  double creepage = r.creepage;
  double force = r.creep.force;
  for (int iteration = 0; iteration < 100 && r.g != 0.0; ++iteration) {
    (r.g < 0.0 ? lo : hi) = omega;
    const double newton_step = r.dg > 0.0 ? -r.g / r.dg : 0.0;
    const double newton = omega + newton_step;
    const bool in_bracket = r.dg > 0.0 && newton > lo && newton < hi;
    // Converged when the last Newton step moves the creepage by less than
    // 1e-4: take it, with F corrected to first order — its error ½F''Δs² is
    // below 1 N (F'' ≲ 2e8 N below the peak) — and the torque balance holds
    // to that order too. From the predictor one evaluation usually suffices.
    const double creepage_step = -R / v_ref * newton_step;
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
