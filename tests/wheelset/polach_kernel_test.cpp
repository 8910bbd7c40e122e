// The Polach force as the wheel solver evaluates it (load-fixed factors from
// polach_scale, computed once per wheelset) against eqs. (8)–(10) written out
// in full, over a dense grid of creepage (creep, peak, full slide, locked),
// speed (down to V = 0), load and every built-in rail condition.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "environment/adhesion_condition.hpp"
#include "wheelset/contact_patch.hpp"

namespace labrador {
namespace {

constexpr double G = 8.4e10;
constexpr ContactGeometry geometry{.a = 5.78e-3, .b = 4.62e-3, .c11 = 4.45};

// eqs. (8)–(10) as the paper writes them, for s ≥ 0: μ = μ0[(1−A)e^(−B·s·V) + A],
// ε = Gπab·c11·s/(4Qμ), F = (2Qμ/π)[kA ε/(1+(kA ε)²) + atan(kS ε)].
double reference_force(const AdhesionCondition& c, double Q, double s, double V) {
  const double pi = std::numbers::pi;
  const double mu = c.mu0 * ((1.0 - c.A) * std::exp(-c.B * s * V) + c.A);
  const double eps = G * pi * geometry.a * geometry.b * geometry.c11 * s / (4.0 * Q * mu);
  const double x = c.kA * eps;
  return 2.0 * Q * mu / pi * (x / (1.0 + x * x) + std::atan(c.kS * eps));
}

TEST(PolachKernel, MatchesEquationsEightToTenOverADenseGrid) {
  int checked = 0;
  for (const NamedAdhesionCondition& named : builtin_adhesion_conditions()) {
    const AdhesionCondition& c = named.condition;
    for (const double Q : {2e3, 30e3, 60e3, 120e3}) {
      const PolachScale scale = polach_scale(geometry, G, Q);
      for (const double V : {0.0, 1e-9, 1e-3, 0.01, 0.5, 5.0, 20.0, 44.7, 80.0}) {
        // Creepage on a logarithmic grid from 1e-12 to 1 (a locked wheel).
        for (double s = 1e-12; s <= 1.0 + 1e-12; s *= 1.1) {
          SCOPED_TRACE(::testing::Message() << named.name << ": Q = " << Q << ", V = " << V << ", s = " << s);
          const CreepForce fast = polach_creep_force(c, scale, s, V);
          // The solver's form is the from-geometry form to the last bit: runs do not change.
          const CreepForce full = polach_creep_force(c, geometry, G, Q, s, V);
          ASSERT_EQ(fast.force, full.force);
          ASSERT_EQ(fast.dforce_dcreepage, full.dforce_dcreepage);
          ASSERT_EQ(fast.friction_coefficient, full.friction_coefficient);
          // …and eqs. (8)–(10) to rounding: a few ulps of the force, and an odd function of s.
          const double reference = reference_force(c, Q, s, V);
          ASSERT_NEAR(fast.force, reference, 1e-14 * reference);
          ASSERT_EQ(polach_creep_force(c, scale, -s, V).force, -fast.force);
          // The derivative the solver uses, against a central difference of the reference.
          const double h = 1e-6 * s;
          const double numeric = (reference_force(c, Q, s + h, V) - reference_force(c, Q, s - h, V)) / (2.0 * h);
          ASSERT_NEAR(fast.dforce_dcreepage, numeric, 1e-6 * std::fabs(numeric) + 1e-6 * Q);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(PolachKernel, ZeroCreepageAndStandstillNeedNoSpecialCase) {
  const AdhesionCondition wet = *find_builtin_adhesion_condition("wet");
  for (const double V : {0.0, 20.0}) {
    const CreepForce f = polach_creep_force(wet, polach_scale(geometry, G, 60e3), 0.0, V);
    EXPECT_EQ(f.force, 0.0);
    // docs/sources.md §2.1: the linear-theory slope (kA + kS)·G·a·b·c11/2.
    EXPECT_NEAR(f.dforce_dcreepage, (wet.kA + wet.kS) * G * geometry.a * geometry.b * geometry.c11 / 2.0,
                1e-12 * f.dforce_dcreepage);
  }
}

}  // namespace
}  // namespace labrador
