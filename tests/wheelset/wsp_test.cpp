// Tests for wheelset/wsp: the two-state WSP controller, its sanding request and
// dynamic-brake isolation (paper §2.6, §2.7, §3.6, §3.7), and the reference
// speed estimator.
//
// Timing convention (wsp.hpp): each sample adds its period to the time a
// condition has held, and a threshold "for longer than T" is met on the first
// sample at which n·period > T. With period 0.01 s and T = 0.02 s that is the
// third sample; with T = 0.3 s the 31st.
#include "wheelset/wsp.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>

namespace labrador {
namespace {

constexpr double period = 0.01;

WspParams enabled_params() {
  WspParams p;
  p.enabled = true;
  p.sample_period = period;
  return p;
}

// One controller sample; the wheels' surface acceleration is 0 (it matters
// only with an estimated reference).
void sample(const WspParams& p, double slide, WspState& s) { wsp_update(p, slide, 0.0, period, s); }

// Samples a constant slide until `done(state)` holds; returns the 1-based
// number of the sample at which it first held, or 0 if not within `limit`.
template <class Done>
int samples_until(const WspParams& p, double slide, WspState& s, Done done, int limit = 1000) {
  for (int n = 1; n <= limit; ++n) {
    sample(p, slide, s);
    if (done(s)) return n;
  }
  return 0;
}

bool is_releasing(const WspState& s) { return s.releasing; }
bool is_applying(const WspState& s) { return !s.releasing; }
bool is_sanding(const WspState& s) { return s.sanding_request; }
bool is_isolated(const WspState& s) { return s.dynamic_brake_isolated; }

// ---- wheel slide -----------------------------------------------------------

TEST(WspSlide, IsTheSpeedDeficitOverTheReference) {
  EXPECT_DOUBLE_EQ(wsp_slide(20.0, 18.0), 0.1);
  EXPECT_DOUBLE_EQ(wsp_slide(20.0, 0.0), 1.0);    // locked wheel
  EXPECT_DOUBLE_EQ(wsp_slide(20.0, 22.0), -0.1);  // wheel faster than the train
  EXPECT_DOUBLE_EQ(wsp_slide(20.0, 20.0), 0.0);
}

TEST(WspSlide, IsZeroAtStandstill) {
  EXPECT_EQ(wsp_slide(0.0, 0.0), 0.0);
  EXPECT_EQ(wsp_slide(0.0, 1.0), 0.0);
  EXPECT_EQ(wsp_slide(-1.0, 0.5), 0.0);
}

// ---- release -----------------------------------------------------------------

// Default release_time 0.02 s: above release_slide for 0.01, 0.02 (not longer), 0.03 s.
TEST(WspRelease, OnFirstSampleLongerThanReleaseTime) {
  const WspParams p = enabled_params();
  WspState s;
  EXPECT_EQ(samples_until(p, 0.10, s, is_releasing), 3);
  EXPECT_EQ(s.releases, 1);
  EXPECT_EQ(s.reapplications, 0);
}

// Release times that are exact multiples of the period, whose running sums
// of 0.01 s round both ways (0.1 → 0.0999…, 0.3 → 0.3000…01).
TEST(WspRelease, ExactMultiplesOfThePeriodAreNotExceededEarly) {
  for (const auto& [time, sample] : {std::pair{0.0, 1}, std::pair{0.05, 6}, std::pair{0.1, 11}, std::pair{0.2, 21},
                                     std::pair{0.3, 31}, std::pair{0.5, 51}}) {
    SCOPED_TRACE("release_time = " + std::to_string(time));
    WspParams p = enabled_params();
    p.release_time = time;
    WspState s;
    EXPECT_EQ(samples_until(p, 0.10, s, is_releasing), sample);
  }
}

// A release time between multiples: 0.025 s is exceeded at 0.03 s.
TEST(WspRelease, ReleaseTimeBetweenSamples) {
  WspParams p = enabled_params();
  p.release_time = 0.025;
  WspState s;
  EXPECT_EQ(samples_until(p, 0.10, s, is_releasing), 3);
}

TEST(WspRelease, PulseShorterThanReleaseTimeDoesNotRelease) {
  const WspParams p = enabled_params();
  WspState s;
  for (int cycle = 0; cycle < 20; ++cycle) {
    sample(p, 0.10, s);  // 0.01 s above
    sample(p, 0.10, s);  // 0.02 s above: not longer than release_time
    sample(p, 0.02, s);  // below: the timer starts again
    EXPECT_FALSE(s.releasing);
  }
  EXPECT_EQ(s.releases, 0);
  // A third sample in a row does release.
  sample(p, 0.10, s);
  sample(p, 0.10, s);
  sample(p, 0.10, s);
  EXPECT_TRUE(s.releasing);
}

TEST(WspRelease, SlideEqualToThresholdDoesNotCount) {
  const WspParams p = enabled_params();
  WspState s;
  EXPECT_EQ(samples_until(p, p.release_slide, s, is_releasing, 200), 0);
  EXPECT_EQ(s.releases, 0);
}

TEST(WspRelease, DisabledNeverReleasesButStillSandsAndIsolates) {
  WspParams p = enabled_params();
  p.enabled = false;
  WspState s;
  for (int n = 0; n < 100; ++n) {
    sample(p, 0.5, s);
    EXPECT_FALSE(s.releasing);
  }
  EXPECT_EQ(s.releases, 0);
  EXPECT_EQ(s.reapplications, 0);
  EXPECT_TRUE(s.sanding_request);
  EXPECT_TRUE(s.dynamic_brake_isolated);
}

// ---- re-application ---------------------------------------------------------

// Released at sample 3; below reapply_slide for 0.01, 0.02, 0.03 s: re-applied
// at the third sample below (reapply_delay 0).
TEST(WspReapply, AfterReapplyTimeWithoutDelay) {
  const WspParams p = enabled_params();
  WspState s;
  ASSERT_EQ(samples_until(p, 0.10, s, is_releasing), 3);
  EXPECT_EQ(samples_until(p, 0.0, s, is_applying), 3);
  EXPECT_EQ(s.releases, 1);
  EXPECT_EQ(s.reapplications, 1);
}

// reapply_time 0.02 s and delay 0.05 s: decided at 0.03 s below, applied 0.05 s later.
TEST(WspReapply, AfterReapplyTimePlusDelay) {
  WspParams p = enabled_params();
  p.reapply_delay = 0.05;
  WspState s;
  ASSERT_EQ(samples_until(p, 0.10, s, is_releasing), 3);
  EXPECT_EQ(samples_until(p, 0.0, s, is_applying), 8);
  EXPECT_EQ(s.reapplications, 1);
}

// A delay of one period re-applies one sample later than no delay.
TEST(WspReapply, EachPeriodOfDelayAddsOneSample) {
  for (int k = 0; k <= 5; ++k) {
    SCOPED_TRACE("delay samples = " + std::to_string(k));
    WspParams p = enabled_params();
    p.reapply_delay = k * period;
    WspState s;
    ASSERT_EQ(samples_until(p, 0.10, s, is_releasing), 3);
    EXPECT_EQ(samples_until(p, 0.0, s, is_applying), 3 + k);
  }
}

TEST(WspReapply, SlideAboveReapplySlideRestartsTheTimer) {
  const WspParams p = enabled_params();
  WspState s;
  ASSERT_EQ(samples_until(p, 0.10, s, is_releasing), 3);
  sample(p, 0.0, s);
  sample(p, 0.0, s);
  sample(p, p.reapply_slide, s);  // not below: restart
  EXPECT_TRUE(s.releasing);
  EXPECT_EQ(samples_until(p, 0.0, s, is_applying), 3);
}

TEST(WspReapply, StaysReleasedWhileTheSlideStaysHigh) {
  const WspParams p = enabled_params();
  WspState s;
  ASSERT_EQ(samples_until(p, 0.10, s, is_releasing), 3);
  EXPECT_EQ(samples_until(p, 0.06, s, is_applying, 500), 0);  // between reapply and release slides
  EXPECT_EQ(s.releases, 1);
  EXPECT_EQ(s.reapplications, 0);
}

// Each cycle: 3 samples above to release, 3 below to re-apply; the release
// timer starts from zero after each re-application.
TEST(WspReapply, CountsReleasesAndReapplications) {
  const WspParams p = enabled_params();
  WspState s;
  for (int cycle = 1; cycle <= 4; ++cycle) {
    EXPECT_EQ(samples_until(p, 0.10, s, is_releasing), 3);
    EXPECT_EQ(s.releases, cycle);
    EXPECT_EQ(s.reapplications, cycle - 1);
    EXPECT_EQ(samples_until(p, 0.0, s, is_applying), 3);
    EXPECT_EQ(s.reapplications, cycle);
  }
}

// With an estimated reference a wheel still spinning up has not re-adhered:
// the slide must be low and the wheel's surface acceleration under
// recovery_acceleration (0.5 m/s²) for longer than reapply_time.
TEST(WspReapply, EstimatedReferenceWaitsForTheWheelToStopAccelerating) {
  WspParams p = enabled_params();
  p.reference = WspReference::estimated;
  WspState s;
  ASSERT_EQ(samples_until(p, 0.10, s, is_releasing), 3);
  for (int n = 0; n < 100; ++n) {
    wsp_update(p, 0.0, 2.0, period, s);
    ASSERT_TRUE(s.releasing) << "sample " << n + 1;
  }
  wsp_update(p, 0.0, 0.1, period, s);
  wsp_update(p, 0.0, 0.1, period, s);
  wsp_update(p, 0.0, 0.6, period, s);  // accelerating again: restart
  EXPECT_TRUE(s.releasing);
  EXPECT_EQ(samples_until(p, 0.0, s, is_applying), 3);
}

TEST(WspReapply, TrueReferenceIgnoresTheWheelAcceleration) {
  const WspParams p = enabled_params();
  WspState s;
  ASSERT_EQ(samples_until(p, 0.10, s, is_releasing), 3);
  wsp_update(p, 0.0, 2.0, period, s);
  wsp_update(p, 0.0, 2.0, period, s);
  EXPECT_TRUE(s.releasing);
  wsp_update(p, 0.0, 2.0, period, s);
  EXPECT_FALSE(s.releasing);
}

// ---- sanding request (§3.7) -------------------------------------------------

// Default sand_trigger_time 0.1 s: requested at the 11th sample above 0.05.
TEST(WspSanding, RequestedAfterTriggerTime) {
  const WspParams p = enabled_params();
  WspState s;
  EXPECT_EQ(samples_until(p, 0.06, s, is_sanding), 11);
}

TEST(WspSanding, StopsAsSoonAsSlideFallsBelowStopSlide) {
  const WspParams p = enabled_params();
  WspState s;
  ASSERT_EQ(samples_until(p, 0.06, s, is_sanding), 11);
  // Below the trigger but not below the stop slide: stays on.
  for (int n = 0; n < 50; ++n) {
    sample(p, 0.02, s);
    EXPECT_TRUE(s.sanding_request);
  }
  sample(p, p.sand_stop_slide, s);  // equal: not below
  EXPECT_TRUE(s.sanding_request);
  sample(p, 0.005, s);  // one sample below
  EXPECT_FALSE(s.sanding_request);
  // A new request needs the full trigger time again.
  EXPECT_EQ(samples_until(p, 0.06, s, is_sanding), 11);
}

TEST(WspSanding, ShortSlideDoesNotRequest) {
  const WspParams p = enabled_params();
  WspState s;
  for (int cycle = 0; cycle < 5; ++cycle) {
    for (int n = 0; n < 10; ++n) sample(p, 0.06, s);  // 0.1 s: not longer
    sample(p, 0.03, s);                               // below trigger: restart
    EXPECT_FALSE(s.sanding_request);
  }
}

// ---- dynamic brake isolation (§2.6) -----------------------------------------

// Default isolation_time 0.3 s: isolated at the 31st sample above 0.15.
TEST(WspIsolation, AfterIsolationTime) {
  const WspParams p = enabled_params();
  WspState s;
  EXPECT_EQ(samples_until(p, 0.2, s, is_isolated), 31);
}

TEST(WspIsolation, LatchesAndNeverClears) {
  const WspParams p = enabled_params();
  WspState s;
  ASSERT_EQ(samples_until(p, 0.2, s, is_isolated), 31);
  for (int n = 0; n < 2000; ++n) {
    sample(p, n % 2 == 0 ? 0.0 : -0.1, s);
    ASSERT_TRUE(s.dynamic_brake_isolated);
  }
}

TEST(WspIsolation, InterruptedSlideDoesNotIsolate) {
  const WspParams p = enabled_params();
  WspState s;
  for (int cycle = 0; cycle < 5; ++cycle) {
    for (int n = 0; n < 30; ++n) sample(p, 0.2, s);  // exactly 0.3 s
    sample(p, 0.1, s);                               // not excessive: restart
    EXPECT_FALSE(s.dynamic_brake_isolated);
  }
}

// ---- reference speed estimator ----------------------------------------------

TEST(WspEstimator, FollowsTheFastestWheelWhenItIsFaster) {
  WspParams p;
  p.estimator_deceleration = 1.5;
  EXPECT_EQ(estimated_reference_speed(p, 20.0, 21.0, 0.01), 21.0);
  // Slower, but within the deceleration limit (20 − 0.015 = 19.985).
  EXPECT_EQ(estimated_reference_speed(p, 20.0, 19.99, 0.01), 19.99);
}

TEST(WspEstimator, FallsAtEstimatorDecelerationWhenAllWheelsSlide) {
  WspParams p;
  p.estimator_deceleration = 2.0;
  EXPECT_DOUBLE_EQ(estimated_reference_speed(p, 20.0, 5.0, 0.01), 19.98);
  // 100 steps of 0.01 s with locked wheels: 2 m/s² for 1 s.
  double v = 20.0;
  for (int n = 0; n < 100; ++n) v = estimated_reference_speed(p, v, 0.0, 0.01);
  EXPECT_NEAR(v, 18.0, 1e-12);
}

TEST(WspEstimator, NeverFallsBelowTheFastestWheel) {
  WspParams p;
  p.estimator_deceleration = 1.5;
  double v = 1.0;
  for (int n = 0; n < 100; ++n) v = estimated_reference_speed(p, v, 0.2, 0.01);
  EXPECT_EQ(v, 0.2);
}

}  // namespace
}  // namespace labrador
