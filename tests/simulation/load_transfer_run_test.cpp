// Load transfer during a stop (paper §2.3): loads follow the pitch balance of
// the last step and always sum to the vehicle's normal weight.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "support/recording.hpp"
#include "support/scenarios.hpp"
#include "vehicle/load_transfer.hpp"

namespace labrador {
namespace {

using testing::value;
using testing::ws;

std::string car(bool load_transfer, const std::string& gradient) {
  return testing::ideal_car("inertia = 0", std::string("load_transfer = { enabled = ") +
                                               (load_transfer ? "true" : "false") +
                                               " }\n[environment]\ninitial_speed = \"60 mph\"\n"
                                               "brake_demand = { demand = \"9 %g\" }\n" +
                                               gradient + "[simulation]\noutput_interval = \"5 ms\"\n");
}

TEST(LoadTransferRun, FrontWheelsetGainsThePitchBalanceAmountAndTheSumIsConserved) {
  const auto s = testing::load(car(true, ""));
  const Model& m = s.model;
  const RunResult r = run(m);
  const Recorder& rec = *r.recording;
  const double weight = 38500.0 * standard_gravity;
  const VehicleModel& vm = m.vehicles[0];
  int checked = 0;
  for (std::size_t row = 2; row < rec.rows(); ++row) {
    double sum = 0.0;
    for (std::size_t j = 1; j <= 4; ++j) sum += value(rec, row, ws(j, "wheel_load"));
    ASSERT_NEAR(sum, weight, 1e-9 * weight);
    // Steady braking at 9 %g with equal forces: the hand balance of
    // load_transfer.hpp with D = 0.09 g and F = m·D/4 (no coupler force).
    if (value(rec, row, "speed") < 1.0) continue;
    const double D = 0.09 * standard_gravity;
    const LoadTransferParams& p = vm.load_transfer;
    const double m_b = 38500.0 - 2.0 * p.bogie_mass;
    const double N1 = 0.5 * m_b * standard_gravity + m_b * D * (p.body_cog_height - p.pivot_height) / vm.bogie_spacing;
    const double P1 = 38500.0 * D / 2.0 - p.bogie_mass * D;
    const double Q1 = 0.5 * (N1 + p.bogie_mass * standard_gravity) +
                      (P1 * p.pivot_height + p.bogie_mass * D * p.bogie_cog_height) / vm.wheelbase;
    EXPECT_NEAR(value(rec, row, ws(1, "wheel_load")), Q1, 1e-6 * Q1);
    EXPECT_GT(value(rec, row, ws(1, "wheel_load")), 0.25 * weight);
    EXPECT_LT(value(rec, row, ws(4, "wheel_load")), 0.25 * weight);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(LoadTransferRun, WithoutLoadTransferLoadsAreStatic) {
  const auto s = testing::load(car(false, ""));
  const RunResult r = run(s.model);
  const Recorder& rec = *r.recording;
  for (std::size_t row = 0; row < rec.rows(); ++row) {
    for (std::size_t j = 1; j <= 4; ++j)
      ASSERT_EQ(value(rec, row, ws(j, "wheel_load")), 38500.0 * standard_gravity / 4.0);
  }
}

TEST(LoadTransferRun, OnAGradientTheLoadsSumToTheNormalComponentOfTheWeight) {
  const auto s = testing::load(car(true, "[[environment.gradient]]\ngradient = \"1 in 30 falling\"\n"));
  const RunResult r = run(s.model);
  const Recorder& rec = *r.recording;
  const double normal = 38500.0 * standard_gravity / std::sqrt(1.0 + 1.0 / 900.0);
  for (std::size_t row = 1; row < rec.rows(); ++row) {
    double sum = 0.0;
    for (std::size_t j = 1; j <= 4; ++j) sum += value(rec, row, ws(j, "wheel_load"));
    ASSERT_NEAR(sum, normal, 1e-9 * normal);
  }
}

}  // namespace
}  // namespace labrador
