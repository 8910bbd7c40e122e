// Tests for wheelset/contact_patch: Polach creep force (paper eqs. 8–11) and
// Tanvir contact temperature (eqs. 14–15), against the derived checks of
// docs/sources.md §2.1, §2.3, §7 and §9.
#include "wheelset/contact_patch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace labrador {
namespace {

// docs/sources.md §2.3 inputs: 60 kN wheel load, Hertz ellipse of a 0.84 m wheel on
// a 300 mm crown (§3.2), c11 for a/b = 1.25 at ν ≈ 0.28, G of paper §3.3.
constexpr double Q = 60e3;
constexpr double G = 8.4e10;
constexpr ContactGeometry geometry{.a = 5.78e-3, .b = 4.62e-3, .c11 = 4.45};

constexpr AdhesionCondition dry{.mu0 = 0.55, .A = 0.40, .B = 0.60, .kA = 1.00, .kS = 0.40};
constexpr AdhesionCondition wet{.mu0 = 0.30, .A = 0.40, .B = 0.20, .kA = 0.30, .kS = 0.10};

// Adhesion coefficient f = F/Q, eq. (11).
double adhesion(const AdhesionCondition& c, double s, double V) {
  return polach_creep_force(c, geometry, G, Q, s, V).force / Q;
}

// docs/sources.md §2.1: d(F/Q)/ds at 0 = (kA + kS)·G·a·b·c11/(2Q).
double small_creep_slope(const AdhesionCondition& c) {
  return (c.kA + c.kS) * G * geometry.a * geometry.b * geometry.c11 / (2.0 * Q);
}

struct Peak {
  double adhesion = 0.0;
  double creepage = 0.0;
};

// Fine scan, step 1e-5 in creepage, up to 30 %.
Peak find_peak(const AdhesionCondition& c, double V) {
  Peak peak;
  for (int i = 1; i <= 30000; ++i) {
    const double s = 1e-5 * i;
    const double f = adhesion(c, s, V);
    if (f > peak.adhesion) peak = {f, s};
  }
  return peak;
}

TEST(PolachFriction, FallsExponentiallyFromMu0ToAMu0) {
  // eq. (8): μ(0) = μ0, μ(∞) = A·μ0, and μ(1/B) = μ0[(1 − A)/e + A].
  EXPECT_DOUBLE_EQ(polach_friction_coefficient(dry, 0.0), dry.mu0);
  EXPECT_NEAR(polach_friction_coefficient(dry, 1e4), dry.A * dry.mu0, 1e-15);
  EXPECT_NEAR(polach_friction_coefficient(dry, 1.0 / dry.B), dry.mu0 * ((1.0 - dry.A) / std::numbers::e + dry.A),
              1e-15);
  EXPECT_LT(polach_friction_coefficient(wet, 2.0), polach_friction_coefficient(wet, 1.0));
}

TEST(PolachCreepForce, ReportsFrictionCoefficientAtSlipVelocity) {
  // w = |s|·V: 5 % creep at 20 m/s is 1 m/s of slip, either sign of s.
  const double expected = polach_friction_coefficient(dry, 1.0);
  EXPECT_DOUBLE_EQ(polach_creep_force(dry, geometry, G, Q, 0.05, 20.0).friction_coefficient, expected);
  EXPECT_DOUBLE_EQ(polach_creep_force(dry, geometry, G, Q, -0.05, 20.0).friction_coefficient, expected);
}

// docs/sources.md §2.1: F/Q → μ(w) → A·μ0 as w → ∞ (eq. 9 with ε → ∞).
TEST(PolachCreepForce, FullSlideAtHighSlipVelocityApproachesAMu0) {
  for (const AdhesionCondition& c : {dry, wet}) {
    const double limit = c.A * c.mu0;
    EXPECT_NEAR(adhesion(c, 1.0, 1000.0), limit, 0.005 * limit);
    EXPECT_NEAR(polach_creep_force(c, geometry, G, Q, 1.0, 1000.0).friction_coefficient, limit, 1e-15);
    // Approached from below: the bracket of eq. (9) tends to π/2 from below.
    EXPECT_LT(adhesion(c, 1.0, 1000.0), limit);
  }
}

// docs/sources.md §9 item 1.
TEST(PolachCreepForce, FullSlideAt20mpsMatchesReference) {
  EXPECT_NEAR(adhesion(dry, 1.0, 20.0), 0.220, 0.002);
  EXPECT_NEAR(adhesion(wet, 1.0, 20.0), 0.12, 0.005);
}

// docs/sources.md §9 item 2: ≈ 116 for the dry set and these inputs.
TEST(PolachCreepForce, SmallCreepSlopeIsLinearTheory) {
  EXPECT_NEAR(small_creep_slope(dry), 116.0, 0.01 * 116.0);
  for (const AdhesionCondition& c : {dry, wet}) {
    for (double V : {0.0, 20.0, 40.0}) {
      SCOPED_TRACE("V = " + std::to_string(V));
      const double expected = small_creep_slope(c);
      const double numeric = adhesion(c, 1e-7, V) / 1e-7;
      EXPECT_NEAR(numeric, expected, 0.01 * expected);
      const double analytic = polach_creep_force(c, geometry, G, Q, 0.0, V).dforce_dcreepage / Q;
      EXPECT_NEAR(analytic, expected, 0.01 * expected);
    }
  }
}

// docs/sources.md §9 item 3 and §2.3.
TEST(PolachCreepForce, PeakAt20mpsMatchesReference) {
  const Peak p_dry = find_peak(dry, 20.0);
  EXPECT_NEAR(p_dry.adhesion, 0.405, 0.01);
  EXPECT_NEAR(p_dry.creepage, 0.025, 0.003);
  const Peak p_wet = find_peak(wet, 20.0);
  EXPECT_NEAR(p_wet.adhesion, 0.227, 0.01);
  EXPECT_NEAR(p_wet.creepage, 0.067, 0.005);
}

// The falling friction term moves the peak to smaller creepage (and lowers it)
// as speed rises: docs/sources.md §2.3, 5 → 20 → 40 m/s.
TEST(PolachCreepForce, PeakCreepageFallsWithSpeed) {
  for (const AdhesionCondition& c : {dry, wet}) {
    const Peak p5 = find_peak(c, 5.0);
    const Peak p20 = find_peak(c, 20.0);
    const Peak p40 = find_peak(c, 40.0);
    EXPECT_GT(p5.creepage, p20.creepage);
    EXPECT_GT(p20.creepage, p40.creepage);
    EXPECT_GT(p5.adhesion, p20.adhesion);
    EXPECT_GT(p20.adhesion, p40.adhesion);
  }
}

// The analytic derivative is zero at the peak the scan found: it changes sign
// across it, which a derivative missing the μ(w) term would not do there.
TEST(PolachCreepForce, DerivativeChangesSignAtPeak) {
  for (const AdhesionCondition& c : {dry, wet}) {
    const Peak p = find_peak(c, 20.0);
    EXPECT_GT(polach_creep_force(c, geometry, G, Q, p.creepage - 2e-5, 20.0).dforce_dcreepage, 0.0);
    EXPECT_LT(polach_creep_force(c, geometry, G, Q, p.creepage + 2e-5, 20.0).dforce_dcreepage, 0.0);
  }
}

TEST(PolachCreepForce, IsOddInCreepageBitForBit) {
  for (const AdhesionCondition& c : {dry, wet}) {
    for (double V : {0.0, 3.0, 20.0, 57.5}) {
      for (double s : {1e-9, 1e-4, 0.003, 0.025, 0.1, 0.37, 1.0, 12.0}) {
        const CreepForce plus = polach_creep_force(c, geometry, G, Q, s, V);
        const CreepForce minus = polach_creep_force(c, geometry, G, Q, -s, V);
        EXPECT_GT(plus.force, 0.0);
        EXPECT_EQ(minus.force, -plus.force);
        EXPECT_EQ(minus.dforce_dcreepage, plus.dforce_dcreepage);
        EXPECT_EQ(minus.friction_coefficient, plus.friction_coefficient);
      }
    }
  }
}

// Central difference with step 1e-6·s; tolerance 1e-4 relative, with a floor
// of 1e-4·Q (F/Q slope 1e-4) where the derivative passes through zero.
TEST(PolachCreepForce, AnalyticDerivativeMatchesFiniteDifference) {
  for (const AdhesionCondition& c : {dry, wet}) {
    for (double V : {0.0, 5.0, 20.0, 40.0}) {
      for (double s : {0.001, 0.003, 0.01, 0.025, 0.05, 0.1, 0.2, 0.45, 0.9}) {
        for (double sign : {1.0, -1.0}) {
          SCOPED_TRACE("V = " + std::to_string(V) + ", s = " + std::to_string(sign * s));
          const double h = 1e-6 * s;
          const double x = sign * s;
          const double numeric = (polach_creep_force(c, geometry, G, Q, x + h, V).force -
                                  polach_creep_force(c, geometry, G, Q, x - h, V).force) /
                                 (2.0 * h);
          const double analytic = polach_creep_force(c, geometry, G, Q, x, V).dforce_dcreepage;
          EXPECT_NEAR(analytic, numeric, 1e-4 * std::max(std::fabs(numeric), Q));
        }
      }
    }
  }
}

// The creep force is bounded by eq. (9): h(ε) ≤ 1/2 + π/2, so F/Q ≤ μ0(1/π + 1).
TEST(PolachCreepForce, IsFiniteAndBoundedAtEdgeCases) {
  struct Case {
    double s, V;
  };
  const std::vector<Case> cases{{0.0, 0.0},   {0.0, 30.0}, {1.0, 0.0},     {-1.0, 0.0}, {1.0, 20.0},   {-1.0, 20.0},
                                {1e6, 100.0}, {-1e6, 0.0}, {1e300, 1e300}, {0.5, 1e5},  {1e-300, 0.0}, {-0.0, 0.0}};
  for (const AdhesionCondition& c : {dry, wet}) {
    for (const Case& k : cases) {
      SCOPED_TRACE(::testing::Message() << "s = " << k.s << ", V = " << k.V);
      for (double load : {Q, 1.0, 1e-6}) {
        const CreepForce f = polach_creep_force(c, geometry, G, load, k.s, k.V);
        EXPECT_TRUE(std::isfinite(f.force));
        EXPECT_TRUE(std::isfinite(f.dforce_dcreepage));
        EXPECT_TRUE(std::isfinite(f.friction_coefficient));
        EXPECT_LE(std::fabs(f.force), load * c.mu0 * (1.0 + 1.0 / std::numbers::pi) * (1 + 1e-12));
      }
    }
  }
  EXPECT_EQ(polach_creep_force(dry, geometry, G, Q, 0.0, 0.0).force, 0.0);
  EXPECT_GT(polach_creep_force(dry, geometry, G, Q, 0.0, 0.0).dforce_dcreepage, 0.0);
}

// A wheel without load (lifted) carries no tangential force; no NaN from 0/0.
TEST(PolachCreepForce, NoLoadGivesNoForce) {
  const CreepForce f = polach_creep_force(dry, geometry, G, 0.0, 0.05, 20.0);
  EXPECT_EQ(f.force, 0.0);
  EXPECT_EQ(f.dforce_dcreepage, 0.0);
  EXPECT_DOUBLE_EQ(f.friction_coefficient, polach_friction_coefficient(dry, 1.0));
}

// eq. (15) for the §3.2 ellipse at 60 kN gives the tabulated 1074 MPa.
TEST(ContactTemperature, MaxPressureIsHertzMean) {
  EXPECT_NEAR(max_contact_pressure(60e3, 5.78e-3, 4.62e-3), 1074e6, 0.01 * 1074e6);
  EXPECT_DOUBLE_EQ(max_contact_pressure(2.0 * 60e3, 5.78e-3, 4.62e-3),
                   2.0 * max_contact_pressure(60e3, 5.78e-3, 4.62e-3));
}

// docs/sources.md §7 and §9 item 14: Q = 60 kN, a = 5.78 mm, P_m = 1074 MPa.
TEST(ContactTemperature, MatchesReferencePoints) {
  const ContactThermalParams p;
  constexpr double Pm = 1074e6;
  constexpr double a = 5.78e-3;
  EXPECT_NEAR(contact_temperature(p, Pm, 0.05, a, 20.0, 0.1), 90.0, 0.9);
  EXPECT_NEAR(contact_temperature(p, Pm, 0.1, a, 30.0, 0.2), 453.0, 4.53);
  EXPECT_NEAR(contact_temperature(p, Pm, 0.05, a, 10.0, 0.2), 131.0, 1.31);
  EXPECT_NEAR(contact_temperature(p, Pm, 0.3, a, 20.0, 0.01), 53.0, 0.53);
}

// Full slide: eq. (14) gives ~1753 °C (above melting); the result is the cap.
TEST(ContactTemperature, CapAppliesInFullSlide) {
  ContactThermalParams uncapped;
  uncapped.cap = 1e9;
  EXPECT_NEAR(contact_temperature(uncapped, 1074e6, 0.05, 5.78e-3, 20.0, 1.0), 1753.0, 17.53);
  const ContactThermalParams p;
  EXPECT_EQ(contact_temperature(p, 1074e6, 0.05, 5.78e-3, 20.0, 1.0), p.cap);
}

TEST(ContactTemperature, ClampsSlipRatioAndSpeed) {
  ContactThermalParams p;
  p.cap = 1e9;
  constexpr double Pm = 1074e6;
  constexpr double a = 5.78e-3;
  EXPECT_EQ(contact_temperature(p, Pm, 0.05, a, 20.0, 0.0), 0.0);
  EXPECT_EQ(contact_temperature(p, Pm, 0.05, a, 0.0, 0.5), 0.0);
  EXPECT_EQ(contact_temperature(p, Pm, 0.05, a, -5.0, 0.5), 0.0);
  EXPECT_EQ(contact_temperature(p, Pm, 0.05, a, 20.0, -0.1), contact_temperature(p, Pm, 0.05, a, 20.0, 0.1));
  EXPECT_EQ(contact_temperature(p, Pm, 0.05, a, 20.0, 3.0), contact_temperature(p, Pm, 0.05, a, 20.0, 1.0));
  EXPECT_TRUE(std::isfinite(contact_temperature(p, Pm, 0.05, a, 20.0, -7.0)));
}

// eq. (14): θ ∝ P_m·μ·√(aV); quadrupling V doubles θ.
TEST(ContactTemperature, ScalesWithSquareRootOfSpeed) {
  ContactThermalParams p;
  p.cap = 1e9;
  const double t10 = contact_temperature(p, 1074e6, 0.05, 5.78e-3, 10.0, 0.2);
  const double t40 = contact_temperature(p, 1074e6, 0.05, 5.78e-3, 40.0, 0.2);
  EXPECT_NEAR(t40 / t10, 2.0, 1e-12);
  EXPECT_NEAR(contact_temperature(p, 1074e6, 0.10, 5.78e-3, 10.0, 0.2) / t10, 2.0, 1e-12);
}

}  // namespace
}  // namespace labrador

namespace labrador {
namespace {

TEST(PolachPeakForce, FindsThePeakOfTheCreepCurveAtPhysicsMdValues) {
  // docs/sources.md §2.3: Q = 60 kN, a = 5.78 mm, b = 4.62 mm, c11 = 4.45, V = 20 m/s.
  const ContactGeometry g{5.78e-3, 4.62e-3, 4.45};
  const PeakCreepForce dry_peak = polach_peak_force(*find_builtin_adhesion_condition("dry"), g, 8.4e10, 60e3, 20.0);
  EXPECT_NEAR(dry_peak.force / 60e3, 0.405, 0.01);
  EXPECT_NEAR(dry_peak.creepage, 0.025, 0.003);
  const PeakCreepForce wet_peak = polach_peak_force(*find_builtin_adhesion_condition("wet"), g, 8.4e10, 60e3, 20.0);
  EXPECT_NEAR(wet_peak.force / 60e3, 0.227, 0.01);
  // No creepage on a fine scan gives more.
  for (double s = 1e-4; s < 1.0; s += 1e-4) {
    ASSERT_LE(polach_creep_force(*find_builtin_adhesion_condition("wet"), g, 8.4e10, 60e3, s, 20.0).force,
              wet_peak.force * (1.0 + 1e-12));
  }
}

// Against a scan of 4,000 creepages per decade over [1e-6, 1], for rail
// conditions spanning the bounds of docs/bounds.md (kS ≤ kA), loads and
// speeds: the search finds the highest peak, not just the first (at high
// speed the curve rises again towards s = 1, where μ has levelled out at Aμ0).
TEST(PolachPeakForce, FindsTheHighestPeakOverRailConditionsLoadsAndSpeeds) {
  const ContactGeometry g{5.78e-3, 4.62e-3, 4.45};
  for (const double mu0 : {0.02, 0.08, 0.3, 0.6})
    for (const double A : {0.1, 0.4, 1.0})
      for (const double B : {0.0, 0.2, 2.0})
        for (const auto& [kA, kS] :
             {std::pair{1.0, 0.4}, std::pair{0.3, 0.1}, std::pair{0.5, 0.5}, std::pair{1.0, 0.01}})
          for (const double load : {20e3, 80e3})
            for (const double V : {2.0, 40.0, 100.0}) {
              const AdhesionCondition c{.mu0 = mu0, .A = A, .B = B, .kA = kA, .kS = kS};
              const PeakCreepForce peak = polach_peak_force(c, g, 8.4e10, load, V);
              double scan = 0.0;
              double scan_s = 0.0;
              for (int i = 0; i <= 24000; ++i) {
                const double s = std::pow(10.0, -6.0 + i / 4000.0);
                const double f = polach_creep_force(c, g, 8.4e10, load, s, V).force;
                if (f > scan) {
                  scan = f;
                  scan_s = s;
                }
              }
              // The scan's points are 5.8e-4 apart in s/s and F is flat at a
              // maximum, so its best is within 1e-6 of the peak; the search may
              // not do worse than the scan, nor report a force the curve lacks.
              ASSERT_GE(peak.force, scan * (1.0 - 1e-12))
                  << "mu0 " << mu0 << " A " << A << " B " << B << " kA " << kA << " kS " << kS << " Q " << load << " V "
                  << V << " scan at " << scan_s;
              ASSERT_LE(peak.force, scan * (1.0 + 1e-6));
              EXPECT_EQ(polach_creep_force(c, g, 8.4e10, load, peak.creepage, V).force, peak.force);
            }
}

TEST(PolachPeakForce, UnloadedWheelGivesNoForce) {
  const ContactGeometry g{5.78e-3, 4.62e-3, 4.45};
  EXPECT_EQ(polach_peak_force(*find_builtin_adhesion_condition("dry"), g, 8.4e10, 0.0, 20.0).force, 0.0);
  EXPECT_TRUE(std::isnan(polach_peak_force(*find_builtin_adhesion_condition("dry"), g, 8.4e10, 60e3,
                                           std::numeric_limits<double>::quiet_NaN())
                             .force));
}

}  // namespace
}  // namespace labrador
