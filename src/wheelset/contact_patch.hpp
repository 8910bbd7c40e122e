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

#include "environment/adhesion_condition.hpp"

namespace labrador {

// Contact geometry of one wheel–rail contact, fixed during a run.
struct ContactGeometry {
  bool operator==(const ContactGeometry&) const = default;
  double a = 0.0;    // longitudinal semi-axis [m]
  double b = 0.0;    // lateral semi-axis [m]
  double c11 = 0.0;  // Kalker's linear-theory coefficient [1]
};

struct CreepForce {
  double force = 0.0;                  // F_x [N], eq. (9)
  double dforce_dcreepage = 0.0;       // ∂F_x/∂s [N], including the μ(w) term
  double friction_coefficient = 0.0;   // μ(w), eq. (8)
};

// eq. (8): μ = μ0[(1−A)e^(−B·w) + A], w ≥ 0 the slip velocity [m/s].
double polach_friction_coefficient(const AdhesionCondition& c, double slip_velocity) noexcept;

// eqs. (8)–(10): F_x and ∂F_x/∂s for creepage s at reference speed V ≥ 0.
// G is the shear modulus [Pa]. Q > 0; Q ≤ 0 (an unloaded wheel) gives F = 0
// rather than NaN; a NaN input gives a NaN force, for the caller to report. Well defined at s = 0 and V = 0; F(−s) = −F(s) bit for bit.
CreepForce polach_creep_force(const AdhesionCondition& c, const ContactGeometry& g,
                              double shear_modulus, double normal_load, double creepage,
                              double reference_speed) noexcept;

// The adhesion the rail can give: the peak of F_x over creepage s ∈ (0, 1] at
// reference speed V, with the creepage at which it occurs (golden-section
// search on the unimodal Polach curve, to 1e-9 in s).
struct PeakCreepForce {
  double force = 0.0;     // [N]
  double creepage = 0.0;  // [1]
};
PeakCreepForce polach_peak_force(const AdhesionCondition& c, const ContactGeometry& g, double shear_modulus,
                                 double normal_load, double reference_speed) noexcept;

// Thermal properties for the Tanvir contact temperature, eq. (14).
struct ContactThermalParams {
  bool operator==(const ContactThermalParams&) const = default;
  double conductivity = 46.0;    // K [W/(m·K)], steel, paper §3.9
  double diffusivity = 0.12e-4;  // α [m²/s], steel, paper §3.9
  double cap = 1000.0;           // upper limit of θ_w [K]; see docs/model.md (eq. 14 exceeds melting in full slide)
};

// eq. (15): P_m = 3N/(2πab) [Pa].
double max_contact_pressure(double normal_load, double a, double b) noexcept;

// eq. (14): θ_w = 2.26·P_m·μ/K·(a·α·V/π)^½·{1 − (1 − s)^½}, with |s| clamped
// to [0, 1] and the result limited to `cap`. V ≥ 0 the vehicle speed.
double contact_temperature(const ContactThermalParams& p, double max_pressure,
                           double friction_coefficient, double a, double speed,
                           double slip_ratio) noexcept;

}  // namespace labrador
