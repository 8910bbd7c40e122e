// Tests for wheelset/friction_brake: the first-order lag of the brake cylinder
// (paper §2.7 item 3), integrated exactly over a step.
#include "wheelset/friction_brake.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace labrador {
namespace {

FrictionBrakeParams lags(double apply, double release) {
  FrictionBrakeParams p;
  p.apply_time_constant = apply;
  p.release_time_constant = release;
  return p;
}

// Rising torque: T = T* + (T0 − T*)·e^(−dt/τ_apply), τ_apply 0.6 s.
TEST(FrictionBrakeLag, ApplicationUsesApplyTimeConstant) {
  const FrictionBrakeParams p = lags(0.6, 0.4);
  EXPECT_NEAR(friction_brake_lag(p, 0.0, 1000.0, 0.1), 1000.0 * (1.0 - std::exp(-0.1 / 0.6)), 1e-9);
  // One time constant: 63.2 % of the way.
  EXPECT_NEAR(friction_brake_lag(p, 0.0, 1000.0, 0.6), 632.1205588, 1e-6);
}

// Falling torque uses τ_release 0.4 s.
TEST(FrictionBrakeLag, ReleaseUsesReleaseTimeConstant) {
  const FrictionBrakeParams p = lags(0.6, 0.4);
  EXPECT_NEAR(friction_brake_lag(p, 1000.0, 0.0, 0.1), 1000.0 * std::exp(-0.1 / 0.4), 1e-9);
  EXPECT_NEAR(friction_brake_lag(p, 1000.0, 0.0, 0.4), 367.8794412, 1e-6);
  EXPECT_NEAR(friction_brake_lag(p, 1000.0, 400.0, 0.4), 400.0 + 600.0 * 0.3678794412, 1e-6);
}

TEST(FrictionBrakeLag, ZeroTimeConstantIsInstantaneous) {
  EXPECT_EQ(friction_brake_lag(lags(0.0, 0.4), 100.0, 900.0, 1e-3), 900.0);
  EXPECT_EQ(friction_brake_lag(lags(0.6, 0.0), 900.0, 100.0, 1e-3), 100.0);
  // Only the direction with τ = 0 is instantaneous.
  EXPECT_LT(friction_brake_lag(lags(0.0, 0.4), 900.0, 100.0, 1e-3), 900.0);
  EXPECT_GT(friction_brake_lag(lags(0.0, 0.4), 900.0, 100.0, 1e-3), 100.0);
}

TEST(FrictionBrakeLag, HeldAtTarget) {
  const FrictionBrakeParams p = lags(0.6, 0.4);
  EXPECT_EQ(friction_brake_lag(p, 500.0, 500.0, 0.1), 500.0);
  EXPECT_EQ(friction_brake_lag(p, 0.0, 0.0, 0.1), 0.0);
}

// n steps of a held target equal the analytic exponential at t = n·dt.
TEST(FrictionBrakeLag, StepsComposeToTheAnalyticExponential) {
  const FrictionBrakeParams p = lags(0.6, 0.4);
  double rising = 0.0;
  double falling = 2000.0;
  for (int n = 1; n <= 300; ++n) {
    rising = friction_brake_lag(p, rising, 1000.0, 0.005);
    falling = friction_brake_lag(p, falling, 0.0, 0.005);
    const double t = 0.005 * n;
    ASSERT_NEAR(rising, 1000.0 * (1.0 - std::exp(-t / 0.6)), 1e-9) << "step " << n;
    ASSERT_NEAR(falling, 2000.0 * std::exp(-t / 0.4), 1e-9) << "step " << n;
    ASSERT_LT(rising, 1000.0);
    ASSERT_GT(falling, 0.0);
  }
}

TEST(FrictionBrakeLag, ResultIsIndependentOfTheStep) {
  const FrictionBrakeParams p = lags(0.6, 0.4);
  const double one = friction_brake_lag(p, 100.0, 800.0, 0.2);
  const double two = friction_brake_lag(p, friction_brake_lag(p, 100.0, 800.0, 0.1), 800.0, 0.1);
  EXPECT_NEAR(one, two, 1e-9);
}

}  // namespace
}  // namespace labrador
