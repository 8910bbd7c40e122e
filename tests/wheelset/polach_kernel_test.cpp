// The Polach force as the wheel solver evaluates it (load-fixed factors from
// polach_scale, computed once per wheelset; the fast kernel's bounded exp and
// atan) against eqs. (8)–(10) written out in full, over a dense grid of
// creepage (creep, peak, full slide, locked), speed (down to V = 0), load and
// every built-in rail condition; and the bounded exp and atan themselves
// against the C library over every argument the kernel can see.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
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
  double worst_force = 0.0;  // largest relative difference fast − reference
  double worst_slope = 0.0;
  for (const NamedAdhesionCondition& named : builtin_adhesion_conditions()) {
    const AdhesionCondition& c = named.condition;
    for (const double Q : {2e3, 30e3, 60e3, 120e3}) {
      const PolachScale scale = polach_scale(geometry, G, Q);
      for (const double V : {0.0, 1e-9, 1e-3, 0.01, 0.5, 5.0, 20.0, 44.7, 80.0}) {
        // Creepage on a logarithmic grid from 1e-12 to 1 (a locked wheel).
        for (double s = 1e-12; s <= 1.0 + 1e-12; s *= 1.1) {
          SCOPED_TRACE(::testing::Message() << named.name << ": Q = " << Q << ", V = " << V << ", s = " << s);
          const CreepForce fast = polach_creep_force(c, scale, s, V, PolachKernel::fast);
          // The reference kernel with load-fixed factors is the from-geometry form to the last bit.
          const CreepForce exact = polach_creep_force(c, scale, s, V, PolachKernel::reference);
          const CreepForce full = polach_creep_force(c, geometry, G, Q, s, V);
          ASSERT_EQ(exact.force, full.force);
          ASSERT_EQ(exact.dforce_dcreepage, full.dforce_dcreepage);
          ASSERT_EQ(exact.friction_coefficient, full.friction_coefficient);
          // The fast kernel within the bound of docs/model.md §Numerics: μ, F and ∂F/∂s
          // to 1e-15 relative (∂F/∂s also to 1e-15 of its linear-theory scale C·(kA+kS)·2Q/π).
          ASSERT_LE(std::fabs(fast.friction_coefficient - exact.friction_coefficient),
                    1e-15 * exact.friction_coefficient);
          ASSERT_LE(std::fabs(fast.force - exact.force), 1e-15 * exact.force);
          const double slope_scale = scale.C * (c.kA + c.kS) * scale.force;
          ASSERT_LE(std::fabs(fast.dforce_dcreepage - exact.dforce_dcreepage),
                    1e-15 * (std::fabs(exact.dforce_dcreepage) + slope_scale));
          worst_force = std::max(worst_force, std::fabs(fast.force - exact.force) / exact.force);
          worst_slope = std::max(worst_slope, std::fabs(fast.dforce_dcreepage - exact.dforce_dcreepage) /
                                                  (std::fabs(exact.dforce_dcreepage) + slope_scale));
          // …and eqs. (8)–(10) to rounding: a few ulps of the force, and an odd function of s.
          const double reference = reference_force(c, Q, s, V);
          ASSERT_NEAR(fast.force, reference, 1e-14 * reference);
          ASSERT_EQ(polach_creep_force(c, scale, -s, V, PolachKernel::fast).force, -fast.force);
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
  std::printf("fast vs reference kernel: force %.2e, slope %.2e (relative, worst of %d)\n", worst_force, worst_slope,
              checked);
}

// Relative error of the bounded forms against the C library's exp and atan
// (themselves within 1 ulp), on a logarithmic grid over the whole domain and a
// fine linear grid where the kernel's arguments lie (B·|s|·V ≤ ~50, kS·ε ≤ ~1e6).
TEST(PolachKernel, BoundedExpAndAtanAgreeWithTheCLibraryOverTheirDomain) {
  constexpr double bound = 2.3e-16;  // docs/model.md §Numerics: about 1 ulp of the result
  double worst_exp = 0.0;
  double worst_atan = 0.0;
  const auto check = [&](double z) {
    // Beyond z = 708, e^(−z) is subnormal and the bounded form gives 0.
    const double e = std::exp(-z);
    if (z < 708.0)
      worst_exp = std::max(worst_exp, std::fabs(bounded::exp_negative(z) - e) / e);
    else
      ASSERT_LE(bounded::exp_negative(z), std::numeric_limits<double>::min());
    if (z > 0.0)
      worst_atan = std::max(worst_atan, std::fabs(bounded::atan_nonnegative(z) - std::atan(z)) / std::atan(z));
  };
  for (double z = 1e-300; z < 1e300; z *= 1.001) check(z);
  for (double z = 0.0; z < 60.0; z += 1.1e-5) check(z);
  EXPECT_LE(worst_exp, bound);
  EXPECT_LE(worst_atan, bound);
  std::printf("bounded exp %.2e, atan %.2e (relative, worst)\n", worst_exp, worst_atan);
  // The edges the kernel relies on: e^0 = 1, underflow to 0, atan(0) = 0, π/2 at
  // infinity, NaN propagated.
  EXPECT_EQ(bounded::exp_negative(0.0), 1.0);
  EXPECT_EQ(bounded::exp_negative(1e6), 0.0);
  EXPECT_EQ(bounded::exp_negative(std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_TRUE(std::isnan(bounded::exp_negative(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_EQ(bounded::atan_nonnegative(0.0), 0.0);
  EXPECT_EQ(bounded::atan_nonnegative(std::numeric_limits<double>::infinity()), std::atan(1e300));
  EXPECT_TRUE(std::isnan(bounded::atan_nonnegative(std::numeric_limits<double>::quiet_NaN())));
}

TEST(PolachKernel, ZeroCreepageAndStandstillNeedNoSpecialCase) {
  const AdhesionCondition wet = *find_builtin_adhesion_condition("wet");
  for (const double V : {0.0, 20.0}) {
    const CreepForce f = polach_creep_force(wet, polach_scale(geometry, G, 60e3), 0.0, V, PolachKernel::fast);
    EXPECT_EQ(f.force, 0.0);
    // docs/sources.md §2.1: the linear-theory slope (kA + kS)·G·a·b·c11/2.
    EXPECT_NEAR(f.dforce_dcreepage, (wet.kA + wet.kS) * G * geometry.a * geometry.b * geometry.c11 / 2.0,
                1e-12 * f.dforce_dcreepage);
  }
}

}  // namespace
}  // namespace labrador
