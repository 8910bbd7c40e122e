// Tests for wheelset/kalker: c11 from Kalker's Table E.3 (docs/sources.md §3.1).
#include "wheelset/kalker.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace labrador {
namespace {

// docs/sources.md §3.1 (Kalker's thesis Table E.3, source data), rows g = 0.1 … 1.0.
constexpr std::array<std::array<double, 3>, 10> table_a_less_b{{
    {2.51, 3.31, 4.85},
    {2.59, 3.37, 4.81},
    {2.68, 3.44, 4.80},
    {2.78, 3.53, 4.82},
    {2.88, 3.62, 4.83},
    {2.98, 3.72, 4.91},
    {3.09, 3.81, 4.97},
    {3.19, 3.91, 5.05},
    {3.29, 4.01, 5.12},
    {3.40, 4.12, 5.20},
}};
constexpr std::array<std::array<double, 3>, 10> table_a_greater_b{{
    {10.7, 11.7, 12.9},
    {6.96, 7.78, 8.82},
    {5.57, 6.34, 7.34},
    {4.84, 5.57, 6.57},
    {4.37, 5.10, 6.11},
    {4.06, 4.78, 5.80},
    {3.82, 4.54, 5.58},
    {3.65, 4.36, 5.42},
    {3.51, 4.22, 5.30},
    {3.40, 4.12, 5.20},
}};
constexpr std::array<double, 3> nu_nodes{0.0, 0.25, 0.5};

// docs/sources.md §9 item 4 and the table's corners.
TEST(KalkerC11, NamedReferenceValues) {
  EXPECT_NEAR(kalker_c11(1.0, 0.25), 4.12, 1e-9);
  EXPECT_NEAR(kalker_c11(1.25, 0.25), 4.36, 1e-9);  // b/a = 0.8
  EXPECT_NEAR(kalker_c11(0.5, 0.25), 3.62, 1e-9);
  EXPECT_NEAR(kalker_c11(0.1, 0.0), 2.51, 1e-9);
  EXPECT_NEAR(kalker_c11(10.0, 0.5), 12.9, 1e-9);
}

// Every table entry, all three ν columns: linear-in-g weight 0 or 1 and
// Lagrange weights (1, 0, 0) reproduce the node.
TEST(KalkerC11, ExactAtEveryTableNode) {
  for (int row = 0; row < 10; ++row) {
    const double g = 0.1 * (row + 1);
    for (int k = 0; k < 3; ++k) {
      SCOPED_TRACE("g = " + std::to_string(g) + ", nu = " + std::to_string(nu_nodes[k]));
      EXPECT_NEAR(kalker_c11(g, nu_nodes[k]), table_a_less_b[row][k], 1e-9);
      EXPECT_NEAR(kalker_c11(1.0 / g, nu_nodes[k]), table_a_greater_b[row][k], 1e-9);
    }
  }
}

// Between rows the interpolation is linear in g (at a ν node).
TEST(KalkerC11, LinearInGBetweenRows) {
  EXPECT_NEAR(kalker_c11(0.55, 0.0), 0.5 * (2.88 + 2.98), 1e-9);
  EXPECT_NEAR(kalker_c11(0.13, 0.5), 0.7 * 4.85 + 0.3 * 4.81, 1e-9);
  EXPECT_NEAR(kalker_c11(1.0 / 0.55, 0.25), 0.5 * (5.10 + 4.78), 1e-9);
  EXPECT_NEAR(kalker_c11(1.0 / 0.95, 0.0), 0.5 * (3.51 + 3.40), 1e-9);
}

// Between ν nodes 1/c11 is a quadratic in ν: its third difference vanishes
// and it passes through the three nodes of its row.
TEST(KalkerC11, InverseIsQuadraticInPoissonRatio) {
  for (double a_over_b : {0.1, 0.37, 0.8, 1.0, 1.25, 3.3, 10.0}) {
    SCOPED_TRACE("a/b = " + std::to_string(a_over_b));
    const double h = 0.1;
    double r[4];
    for (int i = 0; i < 4; ++i) r[i] = 1.0 / kalker_c11(a_over_b, 0.1 + h * i);
    const double third_difference = r[3] - 3.0 * r[2] + 3.0 * r[1] - r[0];
    EXPECT_NEAR(third_difference, 0.0, 1e-13);
    // Its second difference is not zero in general: the law is not linear.
  }
  // docs/sources.md §3.1 [D]: c11(a/b = 1.25, ν = 0.30) = 4.54.
  EXPECT_NEAR(kalker_c11(1.25, 0.30), 4.54, 0.005);
  // docs/sources.md §2.3 uses c11 = 4.45 for ν ≈ 0.28.
  EXPECT_NEAR(kalker_c11(1.25, 0.28), 4.45, 0.02);
}

TEST(KalkerC11, IncreasesWithPoissonRatio) {
  for (double a_over_b : {0.1, 0.15, 0.2, 0.3, 0.5, 0.75, 1.0, 1.25, 2.0, 4.0, 7.0, 10.0}) {
    double previous = kalker_c11(a_over_b, 0.0);
    for (int i = 1; i <= 50; ++i) {
      const double nu = 0.01 * i;
      const double c = kalker_c11(a_over_b, nu);
      EXPECT_GT(c, previous) << "a/b = " << a_over_b << ", nu = " << nu;
      previous = c;
    }
  }
}

// Both tables end in the same g = 1 row.
TEST(KalkerC11, ContinuousAtCircularContact) {
  for (double nu : {0.0, 0.1, 0.25, 0.3, 0.5}) {
    const double at_one = kalker_c11(1.0, nu);
    EXPECT_NEAR(kalker_c11(1.0 - 1e-9, nu), at_one, 1e-7);
    EXPECT_NEAR(kalker_c11(1.0 + 1e-9, nu), at_one, 1e-7);
  }
}

// c11 grows with a/b at ν = 0 and 0.25 across the whole domain (the ν = 0.5
// column has a shallow dip for a < b in Kalker's table, so it is excluded).
TEST(KalkerC11, GrowsWithLongitudinalSemiAxisRatio) {
  for (double nu : {0.0, 0.25}) {
    double previous = kalker_c11(0.1, nu);
    for (int i = 1; i <= 200; ++i) {
      const double a_over_b = 0.1 * std::pow(100.0, i / 200.0);
      const double c = kalker_c11(std::min(a_over_b, 10.0), nu);
      EXPECT_GE(c, previous) << "a/b = " << a_over_b << ", nu = " << nu;
      previous = c;
    }
  }
}

TEST(KalkerC11, ThrowsOutsideDomainNamingValueAndRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double a_over_b : {0.09, 10.1, 0.0, -1.0, nan}) {
    EXPECT_THROW(kalker_c11(a_over_b, 0.25), std::domain_error) << a_over_b;
  }
  for (double nu : {-0.01, 0.51, nan}) {
    EXPECT_THROW(kalker_c11(1.0, nu), std::domain_error) << nu;
  }
  try {
    kalker_c11(10.1, 0.25);
    FAIL() << "no exception";
  } catch (const std::domain_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("10.1"), std::string::npos) << message;
    EXPECT_NE(message.find("[0.1, 10]"), std::string::npos) << message;
  }
  try {
    kalker_c11(1.0, 0.51);
    FAIL() << "no exception";
  } catch (const std::domain_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("0.51"), std::string::npos) << message;
    EXPECT_NE(message.find("[0, 0.5]"), std::string::npos) << message;
  }
  EXPECT_NO_THROW(kalker_c11(0.1, 0.0));
  EXPECT_NO_THROW(kalker_c11(10.0, 0.5));
}

}  // namespace
}  // namespace labrador
