// The radar reference's error model (wheelset/wsp_radar.hpp): bias, latency,
// sample-and-hold at its update period, dropout below its minimum speed, and
// noise of the stated spread.
#include "wheelset/wsp_radar.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace labrador {
namespace {

RadarParams exact() {
  RadarParams p;
  p.noise = 0.0;
  p.latency = 0.0;
  p.bias = 0.0;
  return p;
}

TEST(WspRadar, ABiasScalesTheReadingAndLatencyGivesTheSpeedOfAMomentAgo) {
  RadarParams p = exact();
  p.bias = 0.02;
  RadarState s = initial_radar(p, 30.0, 0);
  radar_update(p, 30.0, -1.0, p.update_period, s);
  EXPECT_DOUBLE_EQ(s.reading, 1.02 * 30.0);
  p.bias = 0.0;
  p.latency = 0.1;
  // Decelerating at 1 m/s²: 0.1 s ago the train was 0.1 m/s faster.
  radar_update(p, 30.0, -1.0, p.update_period, s);
  EXPECT_NEAR(s.reading, 30.1, 1e-12);
  EXPECT_TRUE(s.valid);
}

TEST(WspRadar, AReadingIsHeldUntilTheNextUpdate) {
  const RadarParams p = exact();  // a reading every 20 ms
  RadarState s = initial_radar(p, 30.0, 0);
  const double dt = 0.001;
  double speed = 30.0;
  int changes = 0;
  double last = s.reading;
  for (int k = 0; k < 1000; ++k) {  // 1 s
    speed -= dt;
    radar_update(p, speed, -1.0, dt, s);
    if (s.reading != last) ++changes;
    last = s.reading;
    EXPECT_LE(s.reading - speed, 0.02 + 1e-9);  // never more than one period old
  }
  EXPECT_EQ(changes, 50);
}

TEST(WspRadar, BelowItsMinimumSpeedTheRadarDropsOut) {
  const RadarParams p = exact();
  RadarState s = initial_radar(p, 10.0, 0);
  EXPECT_TRUE(s.valid);
  radar_update(p, 0.9 * p.min_speed, -0.5, p.update_period, s);
  EXPECT_FALSE(s.valid);
  radar_update(p, 2.0 * p.min_speed, -0.5, p.update_period, s);
  EXPECT_TRUE(s.valid);
}

TEST(WspRadar, NoiseHasTheStatedSpreadZeroMeanAndRepeatsForASeed) {
  RadarParams p = exact();
  p.noise = 0.1;
  RadarState s = initial_radar(p, 30.0, 2);
  double sum = 0.0;
  double squares = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    radar_update(p, 30.0, 0.0, p.update_period, s);
    sum += s.reading - 30.0;
    squares += (s.reading - 30.0) * (s.reading - 30.0);
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 4.0 * p.noise / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(squares / n - mean * mean), p.noise, 0.03 * p.noise);
  // The same seed and vehicle: the same readings; another vehicle: others.
  RadarState a = initial_radar(p, 30.0, 2);
  RadarState b = initial_radar(p, 30.0, 2);
  RadarState c = initial_radar(p, 30.0, 3);
  radar_update(p, 30.0, 0.0, p.update_period, a);
  radar_update(p, 30.0, 0.0, p.update_period, b);
  radar_update(p, 30.0, 0.0, p.update_period, c);
  EXPECT_EQ(a.reading, b.reading);
  EXPECT_NE(a.reading, c.reading);
}

}  // namespace
}  // namespace labrador
