// wheelset/contact_patch.hpp — Contact patch module, paper §2.5, §3.3 and §3.9.
//
// Longitudinal creep force of one wheel–rail contact by Polach's method
// without spin (eqs. 8–11), and the contact temperature of Tanvir (1980)
// (eqs. 14–15).
//
// Inputs: normal load Q [N], creepage s [1] (positive when the wheel turns
// slower than it rolls, i.e. braking), reference speed V [m/s] for the slip
// velocity w = |s|·V, the rail condition (μ0, A, B, kA, kS) and the contact
// geometry (semi-axes a, b and Kalker's c11).
// Outputs: creep force F [N] (same sign as s: F(−s) = −F(s)), its derivative
// dF/ds [N] (for the implicit wheel update), the friction coefficient μ(w).
#pragma once

#include <algorithm>
#include <cmath>

#include "environment/adhesion_condition.hpp"
#include "wheelset/bounded_math.hpp"
#include "wheelset/lanes.hpp"

namespace labrador {

// Contact geometry of one wheel–rail contact, fixed during a run.
struct ContactGeometry {
  bool operator==(const ContactGeometry&) const = default;
  double a = 0.0;    // longitudinal semi-axis [m]
  double b = 0.0;    // lateral semi-axis [m]
  double c11 = 0.0;  // Kalker's linear-theory coefficient [1]
};

// D is double for one contact, lanes::Lanes for four side by side
// (wheelset/lanes.hpp).
template <class D>
struct BasicCreepForce {
  D force{};                 // F_x [N], eq. (9)
  D dforce_dcreepage{};      // ∂F_x/∂s [N], including the μ(w) term
  D friction_coefficient{};  // μ(w), eq. (8)
};
using CreepForce = BasicCreepForce<double>;

// eq. (8): μ = μ0[(1−A)e^(−B·w) + A], w ≥ 0 the slip velocity [m/s].
double polach_friction_coefficient(const AdhesionCondition& c, double slip_velocity) noexcept;

// The factors of eqs. (9)–(10) fixed by the contact and its load Q: with
// them, ε = C·|s|/μ and F = (2Q/π)·μ·h(ε). A wheelset's are computed once
// (simulation/compile.cpp) while its load is static, not on every evaluation.
struct PolachScale {
  bool operator==(const PolachScale&) const = default;
  double normal_load = 0.0;  // Q [N]
  double C = 0.0;            // Gπab·c11/(4Q), eq. (10) without s and μ [1]
  double force = 0.0;        // 2Q/π, eq. (9) [N]
};

// G is the shear modulus [Pa].
PolachScale polach_scale(const ContactGeometry& g, double shear_modulus, double normal_load) noexcept;

// How the kernel evaluates the e^(−Bw) of eq. (8) and the atan of eq. (9):
// `reference` calls the C library (lane by lane); `fast`, what runs use
// (Model::polach_kernel), inlines the branch-free bounded forms of
// wheelset/bounded_math.hpp, relative error < 2.3e-16 each, which moves a
// stop no more than rounding does (docs/model.md §Numerics, "Fast kernel";
// tests/simulation/kernel_guard_test.cpp).
enum class PolachKernel : unsigned char { reference, fast };

// What eqs. (8)–(10) take from the rail and the contact: the condition and
// the load-fixed factors, for one contact or lanes of them.
template <class D>
struct PolachTerms {
  D mu0, A, B, kA, kS;      // AdhesionCondition
  D normal_load, C, force;  // PolachScale
};

// The terms of one contact: its rail condition and its load-fixed factors.
[[nodiscard]] inline PolachTerms<double> polach_terms(const AdhesionCondition& c, const PolachScale& k) noexcept {
  return {c.mu0, c.A, c.B, c.kA, c.kS, k.normal_load, k.C, k.force};
}

// eqs. (8)–(10): F_x and ∂F_x/∂s for creepage s at reference speed V ≥ 0.
// Q > 0; Q ≤ 0 (an unloaded wheel) gives F = 0 rather than NaN; a NaN input
// gives a NaN force, for the caller to report. Well defined at s = 0 and
// V = 0; F(−s) = −F(s) bit for bit. Inline (below): the wheel solver's inner loop.
CreepForce polach_creep_force(const AdhesionCondition& c, const PolachScale& k, double creepage, double reference_speed,
                              PolachKernel kernel = PolachKernel::reference) noexcept;

// The same for lanes of contacts (or one, D = double), each lane what the
// scalar form gives it, to the last bit.
template <class D>
BasicCreepForce<D> polach_creep_force(const PolachTerms<D>& c, D creepage, D reference_speed,
                                      PolachKernel kernel) noexcept;

// The same for a contact given by its geometry and load.
CreepForce polach_creep_force(const AdhesionCondition& c, const ContactGeometry& g, double shear_modulus,
                              double normal_load, double creepage, double reference_speed) noexcept;

// The adhesion the rail can give: the highest peak of F_x over creepage
// s ∈ [1e-6, 1] at reference speed V, with the creepage at which it occurs
// (to 1e-9 relative in s); zero for an unloaded wheel. `rival` is the
// highest of the other maxima the search found (another peak, or s = 1 where
// the curve still rises there), 0 if none: how near the answer came to
// being another point of the curve (simulation/peak_tracking.hpp).
struct PeakCreepForce {
  double force = 0.0;     // [N]
  double creepage = 0.0;  // [1]
  double rival = 0.0;     // [N]
};
PeakCreepForce polach_peak_force(const AdhesionCondition& c, const ContactGeometry& g, double shear_modulus,
                                 double normal_load, double reference_speed) noexcept;

// Thermal properties for the Tanvir contact temperature, eq. (14).
struct ContactThermalParams {
  bool operator==(const ContactThermalParams&) const = default;
  double conductivity = 46.0;    // K [W/(m·K)], steel, paper §3.9
  double diffusivity = 0.12e-4;  // α [m²/s], steel, paper §3.9
  double cap = 1000.0;  // upper limit of the rise θ_w [K]; see docs/model.md (eq. 14 exceeds melting in full slide)
  double austenitising_temperature = 1000.15;  // wheel-damage indicator: contact above this [K] (727 °C)
};

// eq. (15): P_m = 3N/(2πab) [Pa].
double max_contact_pressure(double normal_load, double a, double b) noexcept;

// eq. (14): θ_w = 2.26·P_m·μ/K·(a·α·V/π)^½·{1 − (1 − s)^½}, with |s| clamped
// to [0, 1] and the result limited to `cap`. V ≥ 0 the vehicle speed. θ_w is
// the flash temperature rise above the rail [K], not an absolute temperature.
double contact_temperature(const ContactThermalParams& p, double max_pressure, double friction_coefficient, double a,
                           double speed, double slip_ratio) noexcept;

// eq. (14) in two factors: 2.26·P_m/K·(a·α/π)^½, fixed by the contact and its
// load Q (P_m of eq. 15) [K·(s/m)^½], and the rest, evaluated on every wheelset-step.
double contact_temperature_scale(const ContactThermalParams& p, const ContactGeometry& g, double normal_load) noexcept;

// D is double, or lanes::Lanes for four contacts (wheelset/lanes.hpp).
template <class D>
[[nodiscard, gnu::always_inline]] inline D contact_temperature(D scale, D cap, D friction_coefficient, D speed,
                                                               D slip_ratio) noexcept {
  // Slip ratio 1 is a locked wheel; beyond that (or for a negative ratio of
  // the other sign) the square root of eq. (14) would be undefined.
  const D s = lanes::min(lanes::abs(slip_ratio), lanes::broadcast<D>(1.0));
  const D V = lanes::max(speed, lanes::broadcast<D>(0.0));
  return lanes::min(scale * friction_coefficient * lanes::sqrt(V) * (1.0 - lanes::sqrt(1.0 - s)), cap);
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
template <class D>
[[gnu::always_inline]] inline BasicCreepForce<D> polach_creep_force(const PolachTerms<D>& c, D creepage,
                                                                    D reference_speed, PolachKernel kernel) noexcept {
  using lanes::broadcast;
  using lanes::select;
  const bool fast = kernel == PolachKernel::fast;
  const D u = lanes::abs(creepage);
  const D V = lanes::max(reference_speed, broadcast<D>(0.0));
  const D Q = c.normal_load;

  // eq. (8) with w = |s|·V; one exp serves μ and μ'.
  const D Bw = c.B * u * V;
  const D decay = fast ? bounded::exp_negative(Bw) : lanes::each_lane([](double z) { return std::exp(-z); }, Bw);
  const D mu = c.mu0 * ((1.0 - c.A) * decay + c.A);
  const D dmu_du = -c.B * V * c.mu0 * (1.0 - c.A) * decay;

  // No load or no friction: no tangential force (and no 0/0 in eq. 10).
  // Written so that NaN inputs propagate: a run must see them, not a 0.
  const lanes::MaskOf<D> unloaded = (Q <= 0.0) | (mu <= 0.0);

  // eq. (10): ε = Gπab·c11·s/(4Qμ). At ε = 1e60 the bracket of eq. (9) is
  // π/2 to the last bit and h' < 1e-119, so capping ε there changes nothing
  // but keeps absurd inputs (|s| ~ 1e300) from overflowing below.
  const D C = c.C;
  const D eps = lanes::min(C * u / select(unloaded, broadcast<D>(1.0), mu), broadcast<D>(1e60));

  // eq. (9). (1 − x²)/(1 + x²)² is written (2/d − 1)/d, d = 1 + x². Both
  // reciprocals, 1/d and 1/(1 + y²), come from one division: divisions are
  // what the wheel solver's chain waits on (docs/performance.md).
  const D x = c.kA * eps;
  const D y = c.kS * eps;
  const D d = 1.0 + x * x;
  const D e = 1.0 + y * y;
  const D inv_de = 1.0 / (d * e);
  const D inv_d = e * inv_de;
  const D h =
      x * inv_d + (fast ? bounded::atan_nonnegative(y) : lanes::each_lane([](double t) { return std::atan(t); }, y));
  const D dh = c.kA * (2.0 * inv_d - 1.0) * inv_d + c.kS * (d * inv_de);

  const D scale = c.force;
  const D force = scale * mu * h;
  const D dforce = scale * (C * dh + dmu_du * (h - eps * dh));
  const D zero = broadcast<D>(0.0);
  return {select(unloaded, zero, lanes::copysign(force, creepage)), select(unloaded, zero, dforce), mu};
}

inline CreepForce polach_creep_force(const AdhesionCondition& c, const PolachScale& k, double creepage,
                                     double reference_speed, PolachKernel kernel) noexcept {
  return polach_creep_force(polach_terms(c, k), creepage, reference_speed, kernel);
}

}  // namespace labrador
