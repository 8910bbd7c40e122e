// Energy balance over a stop, time-step convergence and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "io/embedded_files.hpp"
#include "simulation/summary.hpp"
#include "support/scenarios.hpp"

namespace labrador {
namespace {

std::string default_scenario() { return std::string(*io::find_embedded_file("default.toml")); }

const std::string full_slide =
    "name = \"full slide\"\n"
    "[train]\npreset = \"class158-tare\"\n"
    "[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"emergency\" }\n"
    "[[environment.adhesion]]\ncondition = \"wet\"\nmu0 = 0.05\n";

std::string with_time_step(std::string text, double dt) {
  return text + "\n[simulation]\ntime_step = " + std::to_string(dt) + "\noutput_interval = 0.1\n";
}

double relative_energy_residual(const io::LoadedScenario& s, const RunResult& r) {
  return summarise(s.model, r).energy.relative_residual();  // (initial − final − Σ work) / initial
}

TEST(EnergyBalance, DefaultScenarioClosesWithinHalfAPercent) {
  const auto s = testing::load(default_scenario());
  const RunResult r = run(s.model, {false});
  ASSERT_EQ(r.reason, EndReason::standstill);
  EXPECT_LT(std::abs(relative_energy_residual(s, r)), 0.005);
  // Friction brake takes most of it on a dry stop; slip is a small part.
  EXPECT_GT(r.statistics.energy.work.friction_brake, 0.8 * r.statistics.energy.initial_kinetic);
}

TEST(EnergyBalance, FullSlideClosesWithinHalfAPercentWithSlipWorkCounted) {
  const auto s = testing::load(full_slide);
  const RunResult r = run(s.model, {false});
  EXPECT_LT(std::abs(relative_energy_residual(s, r)), 0.005);
  // Locked wheels: most of the kinetic energy goes into the contacts, not the brakes.
  EXPECT_GT(r.statistics.energy.work.slip, 0.5 * r.statistics.energy.initial_kinetic);
  EXPECT_GT(r.statistics.energy.work.slip, 5.0 * r.statistics.energy.work.friction_brake);
}

TEST(EnergyBalance, FallingGradientAddsPotentialEnergyToWhatTheBrakesAbsorb) {
  const auto s = testing::load(default_scenario() + "\n[[environment.gradient]]\ngradient = \"1 in 100 falling\"\n");
  const RunResult r = run(s.model, {false});
  EXPECT_LT(r.statistics.energy.work.gradient, 0.0);  // gravity did work on the train
  EXPECT_LT(std::abs(relative_energy_residual(s, r)), 0.005);
}

void expect_converged(const std::string& scenario, double dt) {
  const auto coarse = testing::load(with_time_step(scenario, dt));
  const auto fine = testing::load(with_time_step(scenario, dt / 2));
  const double d1 = testing::stopping_distance(coarse, run(coarse.model, {false}));
  const double d2 = testing::stopping_distance(fine, run(fine.model, {false}));
  EXPECT_LT(std::abs(d1 - d2) / d2, 0.001) << "dt = " << dt << ": " << d1 << " m vs " << d2 << " m";
}

TEST(Convergence, DefaultScenarioChangesLessThanATenthPercentWhenTheStepHalves) {
  expect_converged(default_scenario(), SimulationParams{}.time_step);
}

TEST(Convergence, FullSlideChangesLessThanATenthPercentWhenTheStepHalves) {
  expect_converged(full_slide, SimulationParams{}.time_step);
}

bool bit_identical(const Recorder& a, const Recorder& b) {
  if (a.rows() != b.rows() || a.columns().size() != b.columns().size()) return false;
  for (std::size_t row = 0; row < a.rows(); ++row) {
    const double ta = a.time(row);
    const double tb = b.time(row);
    if (std::memcmp(&ta, &tb, sizeof(double)) != 0) return false;
    for (std::size_t c = 0; c < a.columns().size(); ++c) {
      const double x = a.value(row, c);
      const double y = b.value(row, c);
      if (std::memcmp(&x, &y, sizeof(double)) != 0) return false;
    }
  }
  return true;
}

TEST(Determinism, TwoRunsOfTheSameModelAreBitIdentical) {
  const auto s = testing::load(full_slide);
  const RunResult a = run(s.model);
  const RunResult b = run(s.model);
  EXPECT_TRUE(bit_identical(*a.recording, *b.recording));
  EXPECT_EQ(std::memcmp(&a.final_state.position, &b.final_state.position, sizeof(double)), 0);
  // And a model compiled anew from the same text gives the same result.
  const auto again = testing::load(full_slide);
  EXPECT_TRUE(bit_identical(*a.recording, *run(again.model).recording));
}

}  // namespace
}  // namespace labrador
