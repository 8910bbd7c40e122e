// wheelset/contact_patch.cpp — Polach creep force (§3.3) and Tanvir contact
// temperature (§3.9).
#include "wheelset/contact_patch.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"

namespace labrador {

double polach_friction_coefficient(const AdhesionCondition& c, double slip_velocity) noexcept {
  // eq. (8)
  return c.mu0 * ((1.0 - c.A) * std::exp(-c.B * slip_velocity) + c.A);
}

PolachScale polach_scale(const ContactGeometry& g, double shear_modulus, double normal_load) noexcept {
  const double Q = normal_load;
  return PolachScale{Q, shear_modulus * pi * g.a * g.b * g.c11 / (4.0 * Q), 2.0 * Q / pi};
}

// The force is evaluated for u = |s| and given the sign of s afterwards, so
// F(−s) = −F(s) and ∂F/∂s(−s) = ∂F/∂s(s) hold bit for bit whatever the
// symmetry of the library's atan. With F = (2Q/π)·μ·h(ε), ε = C·u/μ and
// C = Gπab·c11/(4Q) (eq. 10 without μ):
//   h(ε)  = kA ε/(1+(kA ε)²) + atan(kS ε)                              eq. (9)
//   h'(ε) = kA (1−(kA ε)²)/(1+(kA ε)²)² + kS/(1+(kS ε)²)
//   dF/du = (2Q/π)·[C·h'(ε) + μ'(u)·(h − ε h')],  μ'(u) = −B·V·μ0(1−A)e^(−B·u·V).
// At u = 0, h = ε·h' = 0, so the μ' term vanishes and the slope is the
// linear-theory value (kA+kS)·G·a·b·c11/2 of docs/sources.md §2.1 — no special case.
CreepForce polach_creep_force(const AdhesionCondition& c, const ContactGeometry& g, double shear_modulus,
                              double normal_load, double creepage, double reference_speed) noexcept {
  return polach_creep_force(c, polach_scale(g, shear_modulus, normal_load), creepage, reference_speed);
}

PeakCreepForce polach_peak_force(const AdhesionCondition& c, const ContactGeometry& g, double shear_modulus,
                                 double normal_load, double reference_speed) noexcept {
  const auto force = [&](double s) {
    return polach_creep_force(c, g, shear_modulus, normal_load, s, reference_speed).force;
  };
  // Bracket the peak on a logarithmic grid (the curve can rise again towards
  // s = 1 where μ has fallen to Aμ0, so the grid, not unimodality, picks the
  // bracket), then refine by golden section. Each force is evaluated once:
  // the summary's adhesion utilisation calls this per sample and wheelset.
  double best = 1e-6;
  double best_force = force(best);
  for (double s = 1e-6 * 1.25; s <= 1.0; s *= 1.25) {
    if (const double f = force(s); f > best_force) {
      best = s;
      best_force = f;
    }
  }
  constexpr double golden = 0.6180339887498949;
  double lo = best / 1.25;
  double hi = std::min(best * 1.25, 1.0);
  double a = hi - golden * (hi - lo);
  double b = lo + golden * (hi - lo);
  double fa = force(a);
  double fb = force(b);
  while (hi - lo > 1e-9) {
    if (fa < fb) {
      lo = a;
      a = b;
      fa = fb;
      b = lo + golden * (hi - lo);
      fb = force(b);
    } else {
      hi = b;
      b = a;
      fb = fa;
      a = hi - golden * (hi - lo);
      fa = force(a);
    }
  }
  const double s = 0.5 * (lo + hi);
  return {force(s), s};
}

double max_contact_pressure(double normal_load, double a, double b) noexcept {
  // eq. (15)
  return 3.0 * normal_load / (2.0 * pi * a * b);
}

double contact_temperature(const ContactThermalParams& p, double max_pressure, double friction_coefficient, double a,
                           double speed, double slip_ratio) noexcept {
  // Slip ratio 1 is a locked wheel; beyond that (or for a negative ratio of
  // the other sign) the square root of eq. (14) would be undefined.
  const double s = std::min(std::fabs(slip_ratio), 1.0);
  const double V = std::max(speed, 0.0);
  // eq. (14)
  const double theta = 2.26 * max_pressure * friction_coefficient / p.conductivity *
                       std::sqrt(a * p.diffusivity * V / pi) * (1.0 - std::sqrt(1.0 - s));
  return std::min(theta, p.cap);
}

}  // namespace labrador
