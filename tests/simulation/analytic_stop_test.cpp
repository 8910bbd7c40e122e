// Analytic limits of a whole stop (docs/sources.md §6, §9 items 6, 8, 15).
#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "support/scenarios.hpp"

namespace labrador {
namespace {

using testing::ideal_car;
using testing::load;
using testing::stopping_distance;

constexpr double mph90 = 90 * 0.44704;

double ideal_distance(double v0, double a) { return v0 * v0 / (2.0 * a); }

TEST(AnalyticStop, NinePercentGFrom90MphStopsIn917m) {
  const auto s = load(
      ideal_car("inertia = 0", "[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"9 %g\" }\n"));
  const RunResult r = run(s.model, {false});
  ASSERT_EQ(r.reason, EndReason::standstill);
  const double expected = ideal_distance(mph90, 0.09 * standard_gravity);
  EXPECT_NEAR(expected, 917.0, 0.5);  // docs/sources.md §6 table
  EXPECT_NEAR(stopping_distance(s, r), expected, 0.005 * expected);
  EXPECT_NEAR(r.final_state.time, mph90 / (0.09 * standard_gravity), 0.005 * r.final_state.time);
}

TEST(AnalyticStop, NotchThreeEqualsNinePercentGAndSixtyMphStopsIn407m) {
  const auto s = load(
      ideal_car("inertia = 0", "[environment]\ninitial_speed = \"60 mph\"\nbrake_demand = { demand = \"notch 3\" }\n"));
  const RunResult r = run(s.model, {false});
  EXPECT_NEAR(stopping_distance(s, r), 407.0, 0.005 * 407.0);
}

TEST(AnalyticStop, OnePercentFallingGradientLengthensTheStopBy12Point5Percent) {
  const std::string env = "[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"9 %g\" }\n";
  const auto level = load(ideal_car("inertia = 0", env));
  const auto falling = load(ideal_car("inertia = 0", env + "[[environment.gradient]]\ngradient = \"1 % falling\"\n"));
  const double ratio =
      stopping_distance(falling, run(falling.model, {false})) / stopping_distance(level, run(level.model, {false}));
  EXPECT_NEAR(ratio, 0.09 / 0.08, 0.01 * 1.125);
  EXPECT_NEAR(ratio, 1.125, 0.01 * 1.125);
}

TEST(AnalyticStop, RotatingMassAddsFivePointThreePercentWhenBrakeForceIsAppliedAtTheRail) {
  const std::string env = "[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"9 %g\" }\n";
  const auto no_inertia = load(ideal_car("inertia = 0", env));
  const auto with_inertia = load(ideal_car("inertia = \"90 kg m2\", radius = \"0.42 m\"", env));
  const double ratio = stopping_distance(with_inertia, run(with_inertia.model, {false})) /
                       stopping_distance(no_inertia, run(no_inertia.model, {false}));
  // 4 J / R² relative to M: the rotating masses decelerate with the train.
  const double expected = 1.0 + 4.0 * 90.0 / (0.42 * 0.42) / 38500.0;
  EXPECT_NEAR(expected, 1.053, 0.0005);
  EXPECT_NEAR(ratio, 1.053, 0.003);
  EXPECT_NEAR(ratio, expected, 0.001);
}

TEST(AnalyticStop, DemandWithRotatingMassAllowanceGivesTheDemandedDeceleration) {
  const std::string env = "[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"9 %g\" }\n";
  std::string text = ideal_car("inertia = \"90 kg m2\"", env);
  text.replace(text.find("rotating_mass_in_demand = false"), 31, "rotating_mass_in_demand = true");
  const auto s = load(text);
  const double expected = ideal_distance(mph90, 0.09 * standard_gravity);
  EXPECT_NEAR(stopping_distance(s, run(s.model, {false})), expected, 0.005 * expected);
}

TEST(AnalyticStop, StandstillIsLocatedWithinTheStepEvenWithACoarseStep) {
  // With constant deceleration the speed is linear in time, so locating the
  // zero crossing inside the last step is exact whatever the step.
  const auto s = load(ideal_car("inertia = 0",
                                "[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"9 %g\" }\n"
                                "[simulation]\ntime_step = \"47 ms\"\noutput_interval = \"47 ms\"\n"));
  const double expected = ideal_distance(mph90, 0.09 * standard_gravity);
  EXPECT_NEAR(stopping_distance(s, run(s.model, {false})), expected, 1e-3);
}

TEST(AnalyticStop, PneumaticDeadTimeAddsSpeedTimesDeadTime) {
  // A pure dead time t_d before a step application lengthens the stop by v0·t_d.
  const std::string env = "[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"9 %g\" }\n";
  const auto instant = load(ideal_car("inertia = 0", env));
  std::string text = ideal_car("inertia = 0", env);
  text.replace(text.find("dead_time = 0"), 13, "dead_time = \"0.5 s\"");
  const auto delayed = load(text);
  const double extra =
      stopping_distance(delayed, run(delayed.model, {false})) - stopping_distance(instant, run(instant.model, {false}));
  EXPECT_NEAR(extra, mph90 * 0.5, 0.01);
}

TEST(AnalyticStop, FirstOrderLagAddsSpeedTimesTimeConstant) {
  // A first-order lag τ on a step demand loses v0·τ of braking distance
  // (the area between the step and the exponential, times v, for τ ≪ t_stop).
  const std::string env = "[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"9 %g\" }\n";
  const auto instant = load(ideal_car("inertia = 0", env));
  std::string text = ideal_car("inertia = 0", env);
  text.replace(text.find("apply_time_constant = 0"), 23, "apply_time_constant = \"0.6 s\"");
  const auto lagged = load(text);
  const double extra =
      stopping_distance(lagged, run(lagged.model, {false})) - stopping_distance(instant, run(instant.model, {false}));
  // v0·τ minus the second-order term a·τ²/2 (speed falls during the lag),
  // to within the scheme's first-order error: the train feels each step's
  // end-of-step force, at most v0·Δt of distance.
  const double a = 0.09 * standard_gravity;
  EXPECT_NEAR(extra, mph90 * 0.6 - 0.5 * a * 0.6 * 0.6, mph90 * lagged.model.time_step);
}

}  // namespace
}  // namespace labrador
