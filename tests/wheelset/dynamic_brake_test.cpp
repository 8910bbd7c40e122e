// Tests for wheelset/dynamic_brake: the effort curve of paper §3.8, Fig. 8
// (docs/sources.md §9 item 16).
#include "wheelset/dynamic_brake.hpp"

#include <gtest/gtest.h>

#include <string>

namespace labrador {
namespace {

constexpr double eps = 1e-9;

DynamicBrakeParams curve() {
  DynamicBrakeParams p;  // S_fade 2.5, S_base 20, S_top 44.7 m/s, α 0.4
  p.enabled = true;
  p.max_force = 50e3;
  return p;
}

TEST(DynamicBrakeEffort, ZeroAtStandstill) { EXPECT_EQ(dynamic_brake_effort_fraction(curve(), 0.0), 0.0); }

TEST(DynamicBrakeEffort, LinearFadeBelowFadeSpeed) {
  const DynamicBrakeParams p = curve();
  EXPECT_DOUBLE_EQ(dynamic_brake_effort_fraction(p, 0.5), 0.2);
  EXPECT_DOUBLE_EQ(dynamic_brake_effort_fraction(p, 1.25), 0.5);
  EXPECT_DOUBLE_EQ(dynamic_brake_effort_fraction(p, 2.0), 0.8);
}

TEST(DynamicBrakeEffort, FullBetweenFadeAndBaseSpeeds) {
  const DynamicBrakeParams p = curve();
  for (double v : {2.5, 5.0, 10.0, 19.9}) EXPECT_EQ(dynamic_brake_effort_fraction(p, v), 1.0) << v;
}

TEST(DynamicBrakeEffort, ContinuousAtFadeSpeed) {
  const DynamicBrakeParams p = curve();
  const double left = dynamic_brake_effort_fraction(p, p.fade_speed - eps);
  const double right = dynamic_brake_effort_fraction(p, p.fade_speed + eps);
  EXPECT_NEAR(left, 1.0, 1e-8);
  EXPECT_NEAR(right, 1.0, 1e-8);
  EXPECT_LT(left, 1.0);
}

TEST(DynamicBrakeEffort, ContinuousAtBaseSpeed) {
  const DynamicBrakeParams p = curve();
  const double left = dynamic_brake_effort_fraction(p, p.base_speed - eps);
  const double at = dynamic_brake_effort_fraction(p, p.base_speed);
  const double right = dynamic_brake_effort_fraction(p, p.base_speed + eps);
  EXPECT_EQ(left, 1.0);
  EXPECT_NEAR(at, 1.0, 1e-12);
  EXPECT_NEAR(right, 1.0, 1e-8);
  EXPECT_LT(right, 1.0);
}

TEST(DynamicBrakeEffort, AlphaAtTopSpeedAndHeldAbove) {
  const DynamicBrakeParams p = curve();
  EXPECT_NEAR(dynamic_brake_effort_fraction(p, p.top_speed), 0.4, 1e-12);
  // The falling band's formula meets α from the left, too.
  EXPECT_NEAR(dynamic_brake_effort_fraction(p, p.top_speed - eps), 0.4, 1e-8);
  for (double v : {45.0, 50.0, 100.0}) EXPECT_NEAR(dynamic_brake_effort_fraction(p, v), 0.4, 1e-12) << v;
}

TEST(DynamicBrakeEffort, FallsMonotonicallyBetweenBaseAndTopSpeeds) {
  const DynamicBrakeParams p = curve();
  double previous = dynamic_brake_effort_fraction(p, p.base_speed);
  for (int i = 1; i <= 100; ++i) {
    const double v = p.base_speed + (p.top_speed - p.base_speed) * i / 100.0;
    const double f = dynamic_brake_effort_fraction(p, v);
    EXPECT_LT(f, previous) << "v = " << v;
    EXPECT_GE(f, 0.4 - 1e-12);
    previous = f;
  }
}

// F = c1 + c2/v² through (S_base, 1) and (S_top, α), rewritten:
// F(v) = 1 − (1 − α)(1/S_b² − 1/v²)/(1/S_b² − 1/S_t²). At 30 m/s with the
// defaults: 1 − 0.6·(1/400 − 1/900)/(1/400 − 1/1998.09).
TEST(DynamicBrakeEffort, FallingBandIsInverseSquareInSpeed) {
  const DynamicBrakeParams p = curve();
  const double expected = 1.0 - 0.6 * (1.0 / 400.0 - 1.0 / 900.0) / (1.0 / 400.0 - 1.0 / 1998.09);
  EXPECT_NEAR(dynamic_brake_effort_fraction(p, 30.0), expected, 1e-12);
  EXPECT_NEAR(expected, 0.5832, 1e-4);  // the hand value of the line above
}

// With α = (S_base/S_top)² the curve is the pure (S_base/v)² law: c1 = 0.
TEST(DynamicBrakeEffort, PureSquareLawWhenAlphaMatches) {
  DynamicBrakeParams p = curve();
  p.alpha = (p.base_speed / p.top_speed) * (p.base_speed / p.top_speed);
  for (double v : {20.0, 25.0, 30.0, 35.0, 40.0, 44.0}) {
    SCOPED_TRACE("v = " + std::to_string(v));
    EXPECT_NEAR(dynamic_brake_effort_fraction(p, v), (20.0 / v) * (20.0 / v), 1e-12);
  }
}

TEST(DynamicBrakeEffort, OtherCornerSpeeds) {
  DynamicBrakeParams p = curve();
  p.fade_speed = 4.0;
  p.base_speed = 16.0;
  p.top_speed = 32.0;
  p.alpha = 0.5;
  EXPECT_DOUBLE_EQ(dynamic_brake_effort_fraction(p, 1.0), 0.25);
  EXPECT_EQ(dynamic_brake_effort_fraction(p, 4.0), 1.0);
  // c2 = 0.5/(1/256 − 1/1024) = 512/3, c1 = 1 − 2/3 = 1/3; at 24 m/s: 1/3 + (512/3)/576 = 0.62963.
  EXPECT_NEAR(dynamic_brake_effort_fraction(p, 24.0), 1.0 / 3.0 + 512.0 / 3.0 / 576.0, 1e-12);
  EXPECT_NEAR(dynamic_brake_effort_fraction(p, 32.0), 0.5, 1e-12);
}

}  // namespace
}  // namespace labrador
