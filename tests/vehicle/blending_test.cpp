// Tests for vehicle/blending: the dynamic share of the brake demand against
// speed (paper §3.8).
#include "vehicle/blending.hpp"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace labrador {
namespace {

BlendingParams blend(std::vector<BlendPoint> curve) {
  BlendingParams p;
  p.curve = std::move(curve);
  return p;
}

TEST(BlendingFraction, EmptyCurveGivesEverythingToTheDynamicBrake) {
  const BlendingParams p;
  for (double v : {0.0, 1.0, 20.0, 100.0}) EXPECT_EQ(blending_fraction(p, v), 1.0) << v;
}

// 0 below 2 m/s, ramping to 1 at 6 m/s, falling to 0.5 at 40 m/s.
TEST(BlendingFraction, PiecewiseLinearBetweenPoints) {
  const BlendingParams p = blend({{2.0, 0.0}, {6.0, 1.0}, {40.0, 0.5}});
  EXPECT_DOUBLE_EQ(blending_fraction(p, 3.0), 0.25);
  EXPECT_DOUBLE_EQ(blending_fraction(p, 4.0), 0.5);
  EXPECT_DOUBLE_EQ(blending_fraction(p, 23.0), 0.75);
  EXPECT_DOUBLE_EQ(blending_fraction(p, 31.5), 0.625);
}

TEST(BlendingFraction, EqualsThePointsAtTheirSpeeds) {
  const BlendingParams p = blend({{2.0, 0.0}, {6.0, 1.0}, {40.0, 0.5}});
  EXPECT_EQ(blending_fraction(p, 2.0), 0.0);
  EXPECT_EQ(blending_fraction(p, 6.0), 1.0);
  EXPECT_EQ(blending_fraction(p, 40.0), 0.5);
}

TEST(BlendingFraction, HeldBeyondTheEnds) {
  const BlendingParams p = blend({{2.0, 0.2}, {6.0, 1.0}, {40.0, 0.5}});
  EXPECT_EQ(blending_fraction(p, 0.0), 0.2);
  EXPECT_EQ(blending_fraction(p, 1.0), 0.2);
  EXPECT_EQ(blending_fraction(p, 40.1), 0.5);
  EXPECT_EQ(blending_fraction(p, 1000.0), 0.5);
}

TEST(BlendingFraction, SinglePointIsConstant) {
  const BlendingParams p = blend({{10.0, 0.7}});
  for (double v : {0.0, 10.0, 30.0}) EXPECT_EQ(blending_fraction(p, v), 0.7) << v;
}

TEST(BlendingFraction, ContinuousAcrossAKnot) {
  const BlendingParams p = blend({{0.0, 0.0}, {10.0, 1.0}, {20.0, 0.0}});
  EXPECT_NEAR(blending_fraction(p, 10.0 - 1e-9), 1.0, 1e-9);
  EXPECT_NEAR(blending_fraction(p, 10.0 + 1e-9), 1.0, 1e-9);
  EXPECT_LT(blending_fraction(p, 10.0 - 1e-6), 1.0);
  EXPECT_LT(blending_fraction(p, 10.0 + 1e-6), 1.0);
}

}  // namespace
}  // namespace labrador
