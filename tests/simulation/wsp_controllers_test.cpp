// The library of WSP controllers with valves and air as fitted (docs/wsp.md):
// what a controller that never releases, or never re-applies, does to a
// stop; the air a run uses against the dumps it made; the safety timer,
// wheel rotation monitoring and the diameter error of the speed reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "io/input_error.hpp"
#include "simulation/summary.hpp"
#include "support/recording.hpp"
#include "support/scenarios.hpp"

namespace labrador {
namespace {

// Class 158 2-car, 90 mph, emergency, on wet rail of μ0 along the whole line.
std::string low_adhesion(const std::string& wsp, double mu0 = 0.06) {
  return "name = \"wsp controllers\"\n[train]\npreset = \"class158-tare\"\nall_vehicles.wsp = { " + wsp +
         " }\n[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"emergency\" }\n"
         "[[environment.adhesion]]\ncondition = \"wet\"\nmu0 = " +
         std::to_string(mu0) + "\n";
}

constexpr const char* fitted = "enabled = true, valves = { enabled = true }";

double longest_lock(const RunResult& r) {
  double longest = 0.0;
  for (const WheelsetStatistics& w : r.statistics.wheelsets) longest = std::max(longest, w.longest_lock);
  return longest;
}

TEST(WspControllers, EveryShippedControllerStopsTheTrainWithoutLockingAWheel) {
  for (const std::string controller : {"paper", "slip_deceleration", "peak_seeking"}) {
    const auto s = testing::load(low_adhesion(std::string(fitted) + ", controller = \"" + controller + "\""));
    const RunResult r = run(s.model, {false});
    ASSERT_EQ(r.reason, EndReason::standstill) << controller;
    const RunSummary summary = summarise(s.model, r);
    EXPECT_LT(longest_lock(r), 1.0) << controller;
    for (const ChannelSummary& c : summary.wsp.channels) EXPECT_EQ(c.safety_trips.value(), 0.0) << controller;
    EXPECT_GT(summary.wsp.cycles, 8) << controller;
  }
}

TEST(WspControllers, AControllerThatNeverReleasesLocksTheWheelsAndStopsLonger) {
  // slip_deceleration with thresholds no slide reaches: it never holds or dumps.
  const std::string never =
      std::string(fitted) +
      ", controller = \"slip_deceleration\", slip_deceleration = { hold_slide = 1, dump_slide = 1, "
      "recovery_slide = 1, hold_deceleration = 100, dump_deceleration = 100, hold_jerk = 10000 }";
  const auto locked = testing::load(low_adhesion(never));
  const auto working = testing::load(low_adhesion(std::string(fitted) + ", controller = \"slip_deceleration\""));
  const RunResult r = run(locked.model, {false});
  const RunResult w = run(working.model, {false});
  EXPECT_EQ(summarise(locked.model, r).wsp.cycles, 0);
  EXPECT_GT(longest_lock(r), 10.0);
  // Locked wheels slide on the kinetic friction: a longer stop than with WSP.
  EXPECT_GT(summarise(locked.model, r).stopping_distance, 1.05 * summarise(working.model, w).stopping_distance);
}

TEST(WspControllers, AControllerThatReleasesForEverTripsTheSafetyTimerOncePerChannel) {
  // Every wheel set up 5 % small: a rolling wheel reads a 5 % slide, above the
  // paper controller's 4 % re-apply threshold, so once released it never re-applies.
  const auto s = testing::load(low_adhesion(std::string(fitted) + ", diameter_errors = [-0.05, -0.05, -0.05, -0.05]"));
  const RunResult r = run(s.model, {false});
  const RunSummary summary = summarise(s.model, r);
  const double timer = s.model.vehicles[0].wsp.valves.safety_timer;
  const double period = s.model.vehicles[0].wsp.sample_period;
  for (const ChannelSummary& c : summary.wsp.channels) {
    EXPECT_EQ(c.safety_trips.value(), 1.0);
    // The release lasted the timer and one sample at most: then the brake was re-applied.
    EXPECT_GE(c.longest_release.value(), timer);
    EXPECT_LE(c.longest_release.value(), timer + period + 1e-9);
  }
  // Re-applied and with WSP inhibited, the wheels lock on the low adhesion.
  EXPECT_GT(longest_lock(r), 5.0);
}

TEST(WspControllers, TheAirUsedIsTheDumpsTheRelayExhaustsAndWhatTheCylindersHoldAtTheEnd) {
  const auto s = testing::load(low_adhesion(std::string(fitted) + ", controller = \"slip_deceleration\""));
  const RunResult r = run(s.model, {false});
  const State& f = r.final_state;
  for (std::size_t v = 0; v < s.model.vehicles.size(); ++v) {
    const VehicleModel& vm = s.model.vehicles[v];
    const WspValveParams& p = vm.wsp.valves;
    double held = 0.0;
    for (std::size_t j = vm.first_wheelset; j < vm.first_wheelset + vm.wheelset_count; ++j) {
      held += p.cylinder_volume * f.cylinder_pressure[j] / atmospheric_pressure;
    }
    const AirSupplyState& air = f.air[v];
    ASSERT_GT(air.air_dumped, 0.01);
    // Every litre drawn was dumped, exhausted by the relay valve or is still in a cylinder.
    EXPECT_NEAR(air.air_used, air.air_dumped + air.air_released + held, 1e-9 * air.air_used);
    // And the reservoir lost what was drawn less what it was recharged.
    EXPECT_NEAR(air.reservoir_pressure,
                p.reservoir_pressure - (air.air_used - air.air_charged) * atmospheric_pressure / p.reservoir_volume,
                1e-6 * p.reservoir_pressure);
    EXPECT_LE(air.lowest_pressure, air.reservoir_pressure);
  }
  const RunSummary summary = summarise(s.model, r);
  EXPECT_DOUBLE_EQ(summary.wsp.air_used.value(), f.air[0].air_used + f.air[1].air_used);
}

TEST(WspControllers, LongWspActivityDrainsASmallReservoirAndLengthensTheStop) {
  const std::string small =
      "enabled = true, valves = { enabled = true, reservoir_volume = \"20 L\", charging_rate = 0 }";
  const auto drained = testing::load(low_adhesion(small));
  const auto ample = testing::load(low_adhesion(fitted));
  const RunResult d = run(drained.model, {false});
  const RunResult a = run(ample.model, {false});
  const RunSummary sd = summarise(drained.model, d);
  const RunSummary sa = summarise(ample.model, a);
  // Below the brake's 3.8 bar the reservoir can no longer give the demanded force.
  EXPECT_LT(sd.wsp.lowest_reservoir_pressure.value(), 3.8e5);
  EXPECT_LT(sd.wsp.lowest_reservoir_pressure.value(), sa.wsp.lowest_reservoir_pressure.value());
  EXPECT_GT(sd.stopping_distance, sa.stopping_distance);
}

TEST(WspControllers, RotationMonitoringRaisesAnAlarmOnALockedWheelOnly) {
  // WSP not acting: the wheels lock and every channel's monitor raises its alarm.
  const auto off = testing::load(low_adhesion("enabled = false, valves = { enabled = true }"));
  for (const ChannelSummary& c : summarise(off.model, run(off.model, {false})).wsp.channels) {
    EXPECT_GE(c.rotation_alarms.value(), 1.0);
  }
  const auto on = testing::load(low_adhesion(fitted));
  for (const ChannelSummary& c : summarise(on.model, run(on.model, {false})).wsp.channels) {
    EXPECT_EQ(c.rotation_alarms.value(), 0.0);
  }
}

TEST(WspControllers, ADiameterErrorShowsAsASlideOfTheSameSizeWhileRolling) {
  // No brake: every wheel rolls at train speed; the WSP measures ωR(1 + e).
  const auto s = testing::load(
      "name = \"diameter\"\n[train]\npreset = \"class158-tare\"\n"
      "all_vehicles.wsp = { enabled = true, diameter_errors = [0.02, 0, -0.01, 0] }\n"
      "[environment]\ninitial_speed = \"60 mph\"\nbrake_demand = { demand = \"release\" }\n"
      "[simulation]\ntime_limit = \"2 s\"\n");
  const RunResult r = run(s.model);
  const Recorder& rec = *r.recording;
  const std::size_t row = rec.rows() - 1;
  // The wheels roll a hair faster than the train, which drags them down with it: 2e-5 of creep.
  EXPECT_NEAR(testing::value(rec, row, testing::ws(1, "wsp_slide")), -0.02, 1e-4);
  EXPECT_NEAR(testing::value(rec, row, testing::ws(2, "wsp_slide")), 0.0, 1e-4);
  EXPECT_NEAR(testing::value(rec, row, testing::ws(3, "wsp_slide")), 0.01, 1e-4);
  // all_vehicles: the second car's wheelsets have the same errors.
  EXPECT_NEAR(testing::value(rec, row, testing::ws(5, "wsp_slide")), -0.02, 1e-4);
}

TEST(WspControllers, TheValveSignalsAreRecordedByDefaultOnlyWithValvesAsFitted) {
  const auto has = [](const Model& m, const std::string& name) {
    return std::any_of(m.outputs.begin(), m.outputs.end(), [&](const Column& c) { return c.name == name; });
  };
  const auto lagged = testing::load(low_adhesion("enabled = true"));
  EXPECT_FALSE(has(lagged.model, "ws1.cylinder_pressure"));
  EXPECT_FALSE(has(lagged.model, "veh1.reservoir_pressure"));
  EXPECT_TRUE(has(lagged.model, "ws1.wsp_slide"));
  const auto fitted_model = testing::load(low_adhesion(fitted));
  EXPECT_TRUE(has(fitted_model.model, "ws1.cylinder_pressure"));
  EXPECT_TRUE(has(fitted_model.model, "ws8.wsp_valve"));
  EXPECT_TRUE(has(fitted_model.model, "veh2.reservoir_pressure"));
}

std::string refusal(const std::string& text) {
  try {
    testing::load(text);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(WspControllers, UnknownControllersAndHoldsLongerThanTheSafetyTimerAreRefusedByName) {
  const std::string unknown = refusal(low_adhesion("enabled = true, controller = \"bang_bang\""));
  EXPECT_NE(unknown.find("wsp.controller"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("slip_deceleration"), std::string::npos) << unknown;
  const std::string hold = refusal(low_adhesion(
      "enabled = true, valves = { enabled = true, safety_timer = \"1 s\" }, slip_deceleration = { refill_hold = \"1.5 "
      "s\" }"));
  EXPECT_NE(hold.find("refill_hold"), std::string::npos) << hold;
  EXPECT_NE(hold.find("safety_timer"), std::string::npos) << hold;
  const std::string diameters = refusal(low_adhesion("enabled = true, diameter_errors = [0.01]"));
  EXPECT_NE(diameters.find("diameter_errors"), std::string::npos) << diameters;
}

}  // namespace
}  // namespace labrador
