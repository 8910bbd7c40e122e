// WSP on low adhesion (paper §3.6): locking without it, cycling with it, the
// adhesion it uses, and the estimated and radar reference speeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "io/embedded_files.hpp"
#include "support/recording.hpp"
#include "simulation/summary.hpp"
#include "support/scenarios.hpp"

namespace labrador {
namespace {

using testing::value;
using testing::ws;

std::string library(const std::string& name) {
  return std::string(*io::find_embedded_file("library/" + name + ".toml"));
}

// Class 158 2-car, 90 mph, emergency, on μ0 along the whole line (wet shape).
std::string low_adhesion(double mu0, const std::string& wsp) {
  return "name = \"low adhesion\"\n[train]\npreset = \"class158-tare\"\nall_vehicles.wsp = { " + wsp +
         " }\n[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"emergency\" }\n"
         "[[environment.adhesion]]\ncondition = \"wet\"\nmu0 = " +
         std::to_string(mu0) + "\n";
}

TEST(Wsp, WithoutWspAWheelsetLocksOnTheLowAdhesionSection) {
  const auto s = testing::load(library("class158-low-adhesion-no-wsp"));
  const RunResult r = run(s.model, {false});
  double longest = 0.0;
  for (const WheelsetStatistics& w : r.statistics.wheelsets) longest = std::max(longest, w.longest_lock);
  EXPECT_GT(longest, 5.0);
}

TEST(Wsp, WithWspNoWheelsetStaysLockedLongerThanTheReleaseTimePlusPneumaticDelay) {
  const auto s = testing::load(library("class158-low-adhesion-wsp"));
  const RunResult r = run(s.model, {false});
  const VehicleModel& vm = s.model.vehicles[0];
  const WheelsetModel& wm = s.model.wheelsets[0];
  // Detection (release_time, one sample) plus the cylinder venting to the
  // point where the creep torque turns the wheel (within a release time constant).
  const double bound = vm.wsp.release_time + vm.wsp.sample_period + wm.friction_brake.release_time_constant;
  for (const WheelsetStatistics& w : r.statistics.wheelsets) EXPECT_LE(w.longest_lock, bound);
}

TEST(Wsp, CyclesArePresentAndCounted) {
  const auto s = testing::load(library("class158-low-adhesion-wsp"));
  const RunResult r = run(s.model);
  for (const WspState& c : r.final_state.wsp) {
    EXPECT_GT(c.releases, 5);
    // Every release is followed by a re-application, but for one in progress.
    EXPECT_GE(c.reapplications, c.releases - 1);
    EXPECT_LE(c.reapplications, c.releases);
  }
  // The time series shows the releases the controller counted.
  const Recorder& rec = *r.recording;
  int rising = 0;
  for (std::size_t row = 1; row < rec.rows(); ++row) {
    rising += value(rec, row - 1, ws(1, "wsp_status")) == 0.0 && value(rec, row, ws(1, "wsp_status")) == 1.0;
  }
  EXPECT_GT(rising, 0);
  EXPECT_LE(rising, r.final_state.wsp[0].releases);
}

TEST(Wsp, UsesAtLeast85PercentOfTheAvailableAdhesion) {
  for (const double mu0 : {0.05, 0.08, 0.12}) {
    const auto s = testing::load(low_adhesion(mu0, "enabled = true") + "[simulation]\noutput_interval = \"0.1 s\"\n");
    const RunResult r = run(s.model);
    ASSERT_EQ(r.reason, EndReason::standstill);
    // Σ wheel–rail force against Σ Polach peak at each speed (drag excluded).
    EXPECT_GE(summarise(s.model, r).adhesion_utilisation.value(), 0.85) << "mu0 = " << mu0;
  }
}

TEST(Wsp, WspShortensTheStopAgainstLockedWheels) {
  const auto with = testing::load(low_adhesion(0.05, "enabled = true"));
  const auto without = testing::load(low_adhesion(0.05, "enabled = false"));
  EXPECT_LT(testing::stopping_distance(with, run(with.model, {false})),
            0.95 * testing::stopping_distance(without, run(without.model, {false})));
}

TEST(Wsp, EstimatedReferenceSpeedStaysCloseToTheTrainSpeedWhileWheelsSlide) {
  const auto s = testing::load(low_adhesion(0.05, "enabled = true, reference = \"estimated\"") +
                               "[simulation]\noutput_interval = \"5 ms\"\n");
  const RunResult r = run(s.model);
  const Recorder& rec = *r.recording;
  double worst = 0.0;
  int sliding_rows = 0;
  for (std::size_t row = 0; row < rec.rows(); ++row) {
    bool sliding = false;
    for (std::size_t j = 1; j <= 8; ++j) sliding = sliding || value(rec, row, ws(j, "creepage")) > 0.02;
    if (!sliding) continue;
    ++sliding_rows;
    worst = std::max(worst, std::abs(value(rec, row, "veh1.reference_speed") - value(rec, row, "speed")));
  }
  EXPECT_GT(sliding_rows, 100);
  // Stated bound: 2.5 m/s. Every wheel of a car brakes alike, so all slide
  // together and the estimate falls at estimator_deceleration (1.5 m/s²)
  // against the train's ≈ 0.5 m/s² until a release lets the wheels spin up
  // to train speed again (docs/model.md §3.6).
  EXPECT_LT(worst, 2.5) << "worst reference error " << worst << " m/s";
}

TEST(Wsp, EstimatedReferenceStopsNoShorterThanPerfectKnowledge) {
  const auto perfect = testing::load(low_adhesion(0.05, "enabled = true, reference = \"true\""));
  const auto estimated = testing::load(low_adhesion(0.05, "enabled = true, reference = \"estimated\""));
  const double d_true = testing::stopping_distance(perfect, run(perfect.model, {false}));
  const double d_est = testing::stopping_distance(estimated, run(estimated.model, {false}));
  // An estimate from sliding wheels underestimates the slide, so the WSP
  // releases later and the stop is longer (or, at best, equal).
  EXPECT_GE(d_est, d_true * 0.999) << d_est << " m vs " << d_true << " m";
}

TEST(Wsp, EnergyBalanceClosesOverALowAdhesionStopWithWspAndSanding) {
  const auto s = testing::load(library("class158-low-adhesion-wsp-sanding"));
  const RunResult r = run(s.model, {false});
  EXPECT_GT(r.statistics.energy.work.slip,
            0.01 * r.statistics.energy.initial_kinetic);  // slip work is a real part of it
  EXPECT_LT(std::abs(summarise(s.model, r).energy.relative_residual()), 0.005);
}

// Over the rows where every wheelset of the leading car slides by more than
// `sliding`: the mean of true creepage − the slide its WSP measures [1].
struct Underestimate {
  int rows = 0;
  double mean = 0.0;
};
Underestimate slide_underestimate(const std::string& wsp, double sliding) {
  const auto s = testing::load(low_adhesion(0.05, wsp) +
                               "[simulation]\noutput_interval = \"5 ms\"\noutputs = [\"creepage\", \"wsp_slide\"]\n");
  const RunResult r = run(s.model);
  const Recorder& rec = *r.recording;
  Underestimate u;
  for (std::size_t row = 0; row < rec.rows(); ++row) {
    bool all = true;
    double gap = 0.0;
    for (std::size_t j = 1; j <= 4; ++j) {
      all = all && value(rec, row, ws(j, "creepage")) > sliding;
      gap += value(rec, row, ws(j, "creepage")) - value(rec, row, ws(j, "wsp_slide"));
    }
    if (!all) continue;
    ++u.rows;
    u.mean += gap / 4.0;
  }
  if (u.rows > 0) u.mean /= u.rows;
  return u;
}

TEST(Wsp, ARadarSeesTheSlideOfWheelsThatAllSlideTogetherWhichTheWheelsEstimateMisses) {
  // The wheels' estimate falls with the sliding wheels (at estimator_deceleration), so it
  // reads their slide short; the radar measures the ground (its default noise and latency).
  const Underestimate estimated = slide_underestimate("enabled = true, reference = \"estimated\"", 0.05);
  const Underestimate radar = slide_underestimate("enabled = true, reference = \"radar\"", 0.05);
  ASSERT_GT(estimated.rows, 50);
  ASSERT_GT(radar.rows, 50);
  EXPECT_GT(estimated.mean, 0.02) << estimated.mean;
  EXPECT_LT(std::abs(radar.mean), 0.005) << radar.mean;
}

TEST(Wsp, ATrainReferenceReadsTheLeadingCarsSlideBetterThanItsOwnWheels) {
  // The leading car's wheels all slide together; the trailing car's run on rail its
  // wheels conditioned and slide less, so the fastest wheel of the train is nearer the
  // ground speed than the fastest of the leading car.
  const Underestimate estimated = slide_underestimate("enabled = true, reference = \"estimated\"", 0.05);
  const Underestimate train = slide_underestimate("enabled = true, reference = \"train\"", 0.05);
  ASSERT_GT(estimated.rows, 50);
  ASSERT_GT(train.rows, 50);
  EXPECT_LT(train.mean, 0.5 * estimated.mean) << train.mean << " against " << estimated.mean;
}

TEST(Wsp, ABiasedRadarShiftsTheMeasuredSlideByItsBias) {
  // Dry rail, a radar without noise or latency reading 2 % high or low: a
  // rolling wheel (creepage s) reads (b + s)/(1 + b).
  for (const double b : {0.02, -0.02}) {
    const std::string radar =
        "enabled = true, reference = \"radar\", radar = { bias = " + std::to_string(b) + ", noise = 0, latency = 0 }";
    const auto s = testing::load("name = \"dry\"\n[train]\npreset = \"class158-tare\"\nall_vehicles.wsp = { " + radar +
                                 " }\n[environment]\ninitial_speed = \"90 mph\"\n"
                                 "brake_demand = { demand = \"notch 3\" }\n[simulation]\n"
                                 "outputs = [\"speed\", \"creepage\", \"wsp_slide\"]\n");
    const RunResult r = run(s.model);
    const Recorder& rec = *r.recording;
    int rows = 0;
    for (std::size_t row = 0; row < rec.rows(); ++row) {
      if (value(rec, row, "speed") < 15.0 || rec.time(row) < 1.0) continue;
      ++rows;
      for (std::size_t j = 1; j <= 8; ++j) {
        const double creepage = value(rec, row, ws(j, "creepage"));
        // Held between readings: the train slows by ẍ·20 ms ≈ 0.02 m/s, 0.15 % at 15 m/s.
        EXPECT_NEAR(value(rec, row, ws(j, "wsp_slide")), (b + creepage) / (1.0 + b), 2e-3) << "bias " << b;
      }
    }
    EXPECT_GT(rows, 10);
  }
}

}  // namespace
}  // namespace labrador
