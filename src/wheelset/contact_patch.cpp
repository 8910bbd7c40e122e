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

namespace {

// A point of the creep-force curve: creepage, F, dF/ds and μ.
struct CurvePoint {
  double s = 0.0;
  double force = 0.0;
  double slope = 0.0;
  double mu = 0.0;
};

// The local maximum of F between a, where dF/ds > 0, and b, where dF/ds ≤ 0:
// the root of dF/ds by Brent's method (Brent 1973, ch. 4: inverse quadratic
// interpolation where it converges, bisection where it does not), to 1e-9
// relative in s — F is flat there, so F is exact to rounding.
template <class Curve>
CurvePoint refine_peak(const Curve& at, CurvePoint a, CurvePoint b) noexcept {
  CurvePoint c = a;
  double d = b.s - a.s;
  double e = d;
  for (int iteration = 0; iteration < 100; ++iteration) {
    if ((b.slope > 0.0) == (c.slope > 0.0)) {
      c = a;
      d = e = b.s - a.s;
    }
    if (std::fabs(c.slope) < std::fabs(b.slope)) {
      a = b;
      b = c;
      c = a;
    }
    const double tol = 1e-9 * b.s;
    const double m = 0.5 * (c.s - b.s);
    if (std::fabs(m) <= tol || b.slope == 0.0) break;
    if (std::fabs(e) < tol || std::fabs(a.slope) <= std::fabs(b.slope)) {
      d = e = m;
    } else {
      // Secant where only two points are distinct, else inverse quadratic.
      const double ba = b.slope / a.slope;
      double p = 2.0 * m * ba;
      double q = 1.0 - ba;
      if (a.s != c.s) {
        const double ac = a.slope / c.slope;
        const double bc = b.slope / c.slope;
        p = ba * (2.0 * m * ac * (ac - bc) - (b.s - a.s) * (bc - 1.0));
        q = (ac - 1.0) * (bc - 1.0) * (ba - 1.0);
      }
      if (p > 0.0) {
        q = -q;
      } else {
        p = -p;
      }
      const double previous = e;
      e = d;
      if (2.0 * p < 3.0 * m * q - std::fabs(tol * q) && p < std::fabs(0.5 * previous * q)) {
        d = p / q;
      } else {
        d = e = m;
      }
    }
    a = b;
    b = at(b.s + (std::fabs(d) > tol ? d : std::copysign(tol, m)));
  }
  return b;
}

}  // namespace

PeakCreepForce polach_peak_force(const AdhesionCondition& c, const ContactGeometry& g, double shear_modulus,
                                 double normal_load, double reference_speed) noexcept {
  if (!(normal_load > 0.0)) return {};
  const PolachScale k = polach_scale(g, shear_modulus, normal_load);
  const auto at = [&](double s) {
    const CreepForce f = polach_creep_force(c, k, s, reference_speed);
    return CurvePoint{s, f.force, f.dforce_dcreepage, f.friction_coefficient};
  };
  // The curve rises from s = 0 and may have more than one maximum on (0, 1]:
  // after the first it can rise again towards s = 1 as μ levels out at Aμ0
  // while the atan of eq. (9) still grows (kS < kA). So walk up in steps of
  // 2 from well inside the linear range (an eighth of μ0/(C(kA + kS)), where
  // the linear force is (2/π)Qμ0) and refine each maximum the walk brackets.
  // A maximum beyond s exceeds none found so far once (2Q/π)·μ(s)·sup h does
  // not: μ falls with s and h = kA ε/(1 + (kA ε)²) + atan(kS ε) < 1/2 + π/2.
  constexpr double h_bound = 0.5 + 0.5 * pi;
  const double linear_limit = c.mu0 / (k.C * (c.kA + c.kS));
  CurvePoint previous = at(std::clamp(0.125 * linear_limit, 1e-6, 0.5));
  while (previous.slope <= 0.0 && previous.s > 1e-6) previous = at(std::max(0.125 * previous.s, 1e-6));
  CurvePoint best = previous;
  // The two highest maxima found: peaks, and s = 1 where the curve still rises there.
  double first = 0.0;
  double second = 0.0;
  const auto maximum = [&](double force) {
    second = std::max(second, std::min(first, force));
    first = std::max(first, force);
  };
  while (previous.s < 1.0) {
    const CurvePoint next = at(std::min(2.0 * previous.s, 1.0));
    if (previous.slope > 0.0 && next.slope <= 0.0) {
      const CurvePoint peak = refine_peak(at, previous, next);
      maximum(peak.force);
      if (peak.force > best.force) best = peak;
    } else if (next.force > best.force) {
      best = next;
    }
    if (next.s == 1.0 && next.slope > 0.0) maximum(next.force);
    if (k.force * next.mu * h_bound <= best.force) break;
    previous = next;
  }
  return {best.force, best.s, best.force == first ? second : first};
}

double max_contact_pressure(double normal_load, double a, double b) noexcept {
  // eq. (15)
  return 3.0 * normal_load / (2.0 * pi * a * b);
}

namespace {
double temperature_scale(const ContactThermalParams& p, double max_pressure, double a) noexcept {
  return 2.26 * max_pressure / p.conductivity * std::sqrt(a * p.diffusivity / pi);
}
}  // namespace

double contact_temperature_scale(const ContactThermalParams& p, const ContactGeometry& g, double normal_load) noexcept {
  return temperature_scale(p, max_contact_pressure(normal_load, g.a, g.b), g.a);
}

double contact_temperature(const ContactThermalParams& p, double max_pressure, double friction_coefficient, double a,
                           double speed, double slip_ratio) noexcept {
  return contact_temperature(temperature_scale(p, max_pressure, a), p.cap, friction_coefficient, speed, slip_ratio);
}

}  // namespace labrador
