// Tests for wheelset/hertz: Hertz ellipse of a wheel on a rail (docs/sources.md
// §3.2; Johnson, Contact Mechanics, §4.2).
#include "wheelset/hertz.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace labrador {
namespace {

constexpr double E = 210e9;
constexpr double nu = 0.3;
constexpr double E_star = E / (2.0 * (1.0 - nu * nu));

void expect_within_percent(double actual, double expected, double percent) {
  EXPECT_NEAR(actual, expected, 0.01 * percent * std::fabs(expected));
}

// docs/sources.md §9 item 5 and the table of §3.2 (0.84 m wheel, 300 mm crown).
TEST(HertzContact, UicWheelOnRailMatchesReference) {
  struct Row {
    double N, a_mm, b_mm, p0_MPa;
  };
  for (const Row& r : {Row{50e3, 5.44, 4.35, 1011}, Row{60e3, 5.78, 4.62, 1074}, Row{70e3, 6.08, 4.86, 1130},
                       Row{100e3, 6.85, 5.47, 1273}}) {
    SCOPED_TRACE("N = " + std::to_string(r.N));
    const HertzContact c = hertz_contact(r.N, 0.42, 0.30, E, nu);
    expect_within_percent(c.a, r.a_mm * 1e-3, 1.0);
    expect_within_percent(c.b, r.b_mm * 1e-3, 1.0);
    expect_within_percent(c.p0, r.p0_MPa * 1e6, 1.0);
  }
}

// The other two rows of the §3.2 table: 305 mm crown, and a 0.92 m wheel.
TEST(HertzContact, OtherGeometriesMatchReference) {
  struct Row {
    double R_w, R_c, N, a_mm, b_mm, p0_MPa;
  };
  for (const Row& r : {Row{0.42, 0.305, 50e3, 5.42, 4.38, 1005}, Row{0.42, 0.305, 100e3, 6.83, 5.52, 1266},
                       Row{0.46, 0.30, 50e3, 5.68, 4.28, 982}, Row{0.46, 0.30, 100e3, 7.16, 5.39, 1238}}) {
    SCOPED_TRACE("R_w = " + std::to_string(r.R_w) + ", R_c = " + std::to_string(r.R_c) +
                 ", N = " + std::to_string(r.N));
    const HertzContact c = hertz_contact(r.N, r.R_w, r.R_c, E, nu);
    expect_within_percent(c.a, r.a_mm * 1e-3, 1.0);
    expect_within_percent(c.b, r.b_mm * 1e-3, 1.0);
    expect_within_percent(c.p0, r.p0_MPa * 1e6, 1.0);
  }
}

// The result satisfies the defining equations, checked with std::comp_ellint_*
// at the eccentricity implied by the returned semi-axes.
TEST(HertzContact, SatisfiesJohnsonEquations) {
  for (double R_c : {0.30, 0.15, 0.08, 0.02}) {
    SCOPED_TRACE("R_c = " + std::to_string(R_c));
    const double N = 60e3;
    const double R_w = 0.42;
    const HertzContact c = hertz_contact(N, R_w, R_c, E, nu);
    const double A = 1.0 / (2.0 * R_w);
    const double B = 1.0 / (2.0 * R_c);
    ASSERT_GT(c.a, c.b);
    const double e = std::sqrt(1.0 - (c.b / c.a) * (c.b / c.a));
    const double K = std::comp_ellint_1(e);
    const double Ee = std::comp_ellint_2(e);
    EXPECT_NEAR(((c.a / c.b) * (c.a / c.b) * Ee - K) / (K - Ee), B / A, 1e-8 * B / A);
    const double a3 = 3.0 * N * (K - Ee) / (2.0 * std::numbers::pi * E_star * e * e * A);
    EXPECT_NEAR(std::pow(c.a, 3.0), a3, 1e-8 * a3);
    EXPECT_NEAR(c.p0, 3.0 * N / (2.0 * std::numbers::pi * c.a * c.b), 1e-6);
  }
}

// a, b ∝ N^(1/3) at fixed geometry, so p0 ∝ N^(1/3) too and a/b is fixed.
TEST(HertzContact, SemiAxesScaleWithCubeRootOfLoad) {
  const HertzContact c1 = hertz_contact(20e3, 0.42, 0.30, E, nu);
  const HertzContact c8 = hertz_contact(160e3, 0.42, 0.30, E, nu);
  EXPECT_NEAR(c8.a / c1.a, 2.0, 1e-9);
  EXPECT_NEAR(c8.b / c1.b, 2.0, 1e-9);
  EXPECT_NEAR(c8.p0 / c1.p0, 2.0, 1e-9);
}

// R_w = R_c: a sphere of radius R on a plane, a = (3NR/(4E*))^(1/3).
TEST(HertzContact, CircularContactIsHertzSphere) {
  for (double R : {0.3, 0.42}) {
    const double N = 60e3;
    const HertzContact c = hertz_contact(N, R, R, E, nu);
    const double a_sphere = std::cbrt(3.0 * N * R / (4.0 * E_star));
    EXPECT_DOUBLE_EQ(c.a, c.b);
    EXPECT_NEAR(c.a, a_sphere, 1e-12 * a_sphere);
    EXPECT_NEAR(c.p0, 3.0 * N / (2.0 * std::numbers::pi * a_sphere * a_sphere), 1e-6 * c.p0);
  }
}

// Nearly circular contacts join the circle smoothly (no cancellation blow-up).
TEST(HertzContact, NearlyCircularContactIsContinuous) {
  const double N = 60e3;
  const double R = 0.42;
  const double a_sphere = std::cbrt(3.0 * N * R / (4.0 * E_star));
  for (double rel : {1e-12, 1e-9, 1e-6, 1e-3}) {
    SCOPED_TRACE("relative radius difference " + std::to_string(rel));
    const HertzContact c = hertz_contact(N, R, R * (1.0 - rel), E, nu);
    // Rail crown slightly tighter: major axis longitudinal, both axes within
    // O(rel) of the sphere's radius.
    EXPECT_GE(c.a, c.b);
    EXPECT_NEAR(c.a, a_sphere, 2.0 * rel * a_sphere + 1e-15);
    EXPECT_NEAR(c.b, a_sphere, 2.0 * rel * a_sphere + 1e-15);
    EXPECT_NEAR(c.a / c.b - 1.0, 0.0, 2.0 * rel);
    EXPECT_GT(c.a / c.b - 1.0, 0.1 * rel);
  }
}

// B < A (crown flatter than the wheel is round): the major axis is lateral.
// Swapping the two radii swaps the semi-axes exactly.
TEST(HertzContact, MajorAxisFollowsSmallerCurvature) {
  const HertzContact usual = hertz_contact(60e3, 0.42, 0.30, E, nu);
  const HertzContact swapped = hertz_contact(60e3, 0.30, 0.42, E, nu);
  EXPECT_GT(usual.a, usual.b);
  EXPECT_LT(swapped.a, swapped.b);
  EXPECT_DOUBLE_EQ(swapped.a, usual.b);
  EXPECT_DOUBLE_EQ(swapped.b, usual.a);
  EXPECT_DOUBLE_EQ(swapped.p0, usual.p0);
}

TEST(HertzContact, ExtremeCurvatureRatioStaysFinite) {
  const HertzContact c = hertz_contact(60e3, 0.42, 1e-4, E, nu);
  EXPECT_TRUE(std::isfinite(c.a));
  EXPECT_TRUE(std::isfinite(c.b));
  EXPECT_GT(c.a, 10.0 * c.b);
  EXPECT_GT(c.b, 0.0);
}

TEST(HertzContact, ThrowsForNonPositiveInputs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(hertz_contact(0.0, 0.42, 0.30, E, nu), std::domain_error);
  EXPECT_THROW(hertz_contact(-1.0, 0.42, 0.30, E, nu), std::domain_error);
  EXPECT_THROW(hertz_contact(60e3, 0.0, 0.30, E, nu), std::domain_error);
  EXPECT_THROW(hertz_contact(60e3, 0.42, -0.30, E, nu), std::domain_error);
  EXPECT_THROW(hertz_contact(60e3, 0.42, 0.30, 0.0, nu), std::domain_error);
  EXPECT_THROW(hertz_contact(60e3, 0.42, 0.30, E, -0.1), std::domain_error);
  EXPECT_THROW(hertz_contact(60e3, 0.42, 0.30, E, 0.5), std::domain_error);
  EXPECT_THROW(hertz_contact(nan, 0.42, 0.30, E, nu), std::domain_error);
  EXPECT_THROW(hertz_contact(60e3, 0.42, nan, E, nu), std::domain_error);
  try {
    hertz_contact(60e3, -0.42, 0.30, E, nu);
    FAIL() << "no exception";
  } catch (const std::domain_error& error) {
    EXPECT_NE(std::string(error.what()).find("-0.42"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace labrador
