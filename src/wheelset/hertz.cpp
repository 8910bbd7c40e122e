// wheelset/hertz.cpp — Hertz contact ellipse (docs/sources.md §3.2; Johnson,
// Contact Mechanics, §4.2).
#include "wheelset/hertz.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/constants.hpp"

namespace labrador {
namespace {

[[noreturn]] void throw_invalid(const char* what, double value, const char* expected) {
  // Shortest round-trip form: 10.1 reads "10.1", 0.0999999 is not shown as 0.1.
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  throw std::domain_error(std::string("hertz_contact: ") + what + " = " + std::string(buffer, end) + ", expected " +
                          expected);
}

// The two combinations of complete elliptic integrals (modulus e) that the
// Hertz ellipse needs:
//   n(e) = (a/b)²E(e) − K(e) = E/(1 − e²) − K   (= e·dK/de)
//   d(e) = [K(e) − E(e)]/e²                     (= −(1/e)·dE/de)
// so that B/A = n/(e²·d) and a³ = 3N·d/(2π E* A). For small e both
// differences cancel catastrophically (K − E ≈ πe²/4), so there they come
// from the power series, all of whose terms are positive:
//   K = (π/2) Σ c_k² e^(2k),  E = (π/2) Σ c_k² e^(2k)/(1 − 2k),  c_k = (2k−1)!!/(2k)!!.
// std::comp_ellint_* take the modulus k = e.
struct EllipseTerms {
  double n = 0.0;
  double d = 0.0;
};

EllipseTerms ellipse_terms(double e) {
  EllipseTerms t;
  if (e < 0.1) {
    // 12 terms: the first one omitted is below 1e-24 of the leading one.
    const double e2 = e * e;
    double c2 = 1.0;     // c_k²
    double power = 1.0;  // e^(2k−2)
    for (int k = 1; k <= 12; ++k) {
      const double two_k = 2.0 * k;
      const double c = (two_k - 1.0) / two_k;
      c2 *= c * c;
      t.n += two_k * c2 * power * e2;
      t.d += two_k * c2 * power / (two_k - 1.0);
      power *= e2;
    }
    t.n *= 0.5 * pi;
    t.d *= 0.5 * pi;
  } else {
    const double K = std::comp_ellint_1(e);
    const double E = std::comp_ellint_2(e);
    t.n = E / ((1.0 - e) * (1.0 + e)) - K;
    t.d = (K - E) / (e * e);
  }
  return t;
}

// Curvature ratio B/A ≥ 1 of the ellipse of eccentricity e ∈ (0, 1); it rises
// monotonically from 1 at e → 0 to ∞ at e → 1.
double curvature_ratio(double e) {
  const EllipseTerms t = ellipse_terms(e);
  return t.n / (e * e * t.d);
}

}  // namespace

HertzContact hertz_contact(double normal_load, double wheel_radius, double rail_crown_radius, double youngs_modulus,
                           double poisson_ratio) {
  // Negated comparisons so that NaN is rejected too.
  if (!(normal_load > 0.0)) throw_invalid("normal load [N]", normal_load, "> 0");
  if (!(wheel_radius > 0.0)) throw_invalid("wheel radius [m]", wheel_radius, "> 0");
  if (!(rail_crown_radius > 0.0)) {
    throw_invalid("rail crown radius [m]", rail_crown_radius, "> 0");
  }
  if (!(youngs_modulus > 0.0)) throw_invalid("Young's modulus [Pa]", youngs_modulus, "> 0");
  if (!(poisson_ratio >= 0.0 && poisson_ratio < 0.5)) {
    throw_invalid("Poisson's ratio", poisson_ratio, "in [0, 0.5)");
  }

  const double N = normal_load;
  // Relative curvatures: A longitudinal (wheel rolling radius), B lateral
  // (rail crown; the conical tread is flat laterally, the rail straight).
  const double A = 1.0 / (2.0 * wheel_radius);
  const double B = 1.0 / (2.0 * rail_crown_radius);
  // Wheel and rail of the same steel: 1/E* = 2(1 − ν²)/E.
  const double E_star = youngs_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio));

  // The major semi-axis lies along the smaller relative curvature.
  const double curvature_min = std::min(A, B);
  const double ratio = std::max(A, B) / curvature_min;

  // Eccentricity: e = 0 for a circle; otherwise bisection on (0, 1), where
  // the curvature ratio is monotonic, so the bracket always holds. 60
  // halvings take the bracket below 1e-18 (or until the midpoint stops
  // moving), well past the ~1e-12 the semi-axes need.
  double e = 0.0;
  if (ratio > 1.0) {
    double lo = 0.0;
    double hi = 1.0;
    for (int iteration = 0; iteration < 60; ++iteration) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      if (curvature_ratio(mid) < ratio) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    e = 0.5 * (lo + hi);
  }

  // Johnson (4.39): A = 3N(K − E)/(2π E* e² a³), a the major semi-axis. At
  // e = 0, d = π/4 and this is Hertz's sphere a = (3NR/(4E*))^(1/3), A = 1/(2R).
  const double major = std::cbrt(3.0 * N * ellipse_terms(e).d / (2.0 * pi * E_star * curvature_min));
  const double minor = major * std::sqrt((1.0 - e) * (1.0 + e));

  HertzContact contact;
  // Return the semi-axes in the track frame: a rolling direction, b lateral.
  contact.a = A <= B ? major : minor;
  contact.b = A <= B ? minor : major;
  contact.p0 = 3.0 * N / (2.0 * pi * contact.a * contact.b);
  return contact;
}

}  // namespace labrador
