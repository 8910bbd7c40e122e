// Tests for vehicle/load_transfer: the quasi-static pitch balance of a body on
// two bogies of two wheelsets (paper §2.3). Wheelset 1 leads.
#include "vehicle/load_transfer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "core/constants.hpp"

namespace labrador {
namespace {

constexpr double g = standard_gravity;
constexpr double L = 16.0;  // bogie spacing [m]
constexpr double w = 2.6;   // wheelbase [m]

LoadTransferParams defaults() {
  LoadTransferParams p;  // m_g 7 t; h_b 1.6, h_g 0.55, h_p 0.75, h_c 1.0 m
  p.enabled = true;
  return p;
}

LoadTransferInputs car(double deceleration, std::array<double, 4> forces, double normal_gravity = g) {
  LoadTransferInputs in;
  in.mass = 38500.0;
  in.normal_gravity = normal_gravity;
  in.deceleration = deceleration;
  in.wheel_rail_force = forces;
  in.bogie_spacing = L;
  in.wheelbase = w;
  return in;
}

double sum(const std::array<double, 4>& q) { return q[0] + q[1] + q[2] + q[3]; }

// Pitch moment of the loads about the rail-level point midway along the car,
// positive nose-down: wheelsets at ±L/2 ± w/2.
double load_moment(const std::array<double, 4>& q) {
  return q[0] * (L + w) / 2.0 + q[1] * (L - w) / 2.0 - q[2] * (L - w) / 2.0 - q[3] * (L + w) / 2.0;
}

// The d'Alembert loads m·D at the centres of gravity and the coupler force
// C = ΣF − m·D at coupler height, about the same point (F acts at rail level).
double applied_moment(const LoadTransferParams& p, const LoadTransferInputs& in) {
  const double m_b = in.mass - 2.0 * p.bogie_mass;
  const double C = sum(in.wheel_rail_force) - in.mass * in.deceleration;
  return m_b * in.deceleration * p.body_cog_height + 2.0 * p.bogie_mass * in.deceleration * p.bogie_cog_height +
         C * p.coupler_height;
}

// m = 38.5 t (body 24.5 t), D = 0.9 m/s², F = m·D/4 = 8662.5 N each, so C = 0.
//   body: m_b·D·(h_b − h_p)/L = 24500·0.9·0.85/16 = 1171.40625 N
//         N_1,2 = 240262.925/2 ± 1171.40625 = 121302.86875, 118960.05625 N
//   bogie: P = 2·8662.5 − 7000·0.9 = 11025 N;
//          (P·h_p + m_g·D·h_g)/w = (8268.75 + 3465)/2.6 = 4512.980769 N
//   Q_1,2 = (121302.86875 + 68646.55)/2 ± 4512.980769
//   Q_3,4 = (118960.05625 + 68646.55)/2 ± 4512.980769
TEST(LoadTransfer, HandComputedSingleCar) {
  const double F = 38500.0 * 0.9 / 4.0;
  const std::array<double, 4> q = wheelset_loads(defaults(), car(0.9, {F, F, F, F}));
  EXPECT_NEAR(q[0], 99487.690144, 1e-5);
  EXPECT_NEAR(q[1], 90461.728606, 1e-5);
  EXPECT_NEAR(q[2], 98316.283894, 1e-5);
  EXPECT_NEAR(q[3], 89290.322356, 1e-5);
  EXPECT_NEAR(sum(q), 377556.025, 1e-6);  // 38500·9.80665
}

TEST(LoadTransfer, StaticLoadsWithoutDecelerationOrForces) {
  const std::array<double, 4> q = wheelset_loads(defaults(), car(0.0, {0.0, 0.0, 0.0, 0.0}));
  for (double load : q) EXPECT_NEAR(load, 38500.0 * g / 4.0, 1e-9);
}

TEST(LoadTransfer, BrakingLoadsTheFrontAndUnloadsTheRear) {
  const double F = 38500.0 * 0.9 / 4.0;
  const std::array<double, 4> q = wheelset_loads(defaults(), car(0.9, {F, F, F, F}));
  const double static_load = 38500.0 * g / 4.0;
  EXPECT_GT(q[0], static_load);
  EXPECT_LT(q[3], static_load);
  EXPECT_GT(q[0] + q[1], 2.0 * static_load);  // leading bogie
  EXPECT_LT(q[2] + q[3], 2.0 * static_load);  // trailing bogie
  EXPECT_GT(q[0], q[1]);                      // within each bogie, too
  EXPECT_GT(q[2], q[3]);
  EXPECT_GT(q[0], q[2]);
  EXPECT_GT(q[1], q[3]);
}

struct Case {
  std::string name;
  double deceleration;
  std::array<double, 4> forces;
  double normal_gravity;
};

std::array<Case, 6> cases() {
  const double i = 0.025;  // 1 in 40
  const double cos_theta = 1.0 / std::sqrt(1.0 + i * i);
  return {{
      {"equal forces", 0.9, {8662.5, 8662.5, 8662.5, 8662.5}, g},
      {"pushed by the car behind", 0.9, {12000.0, 12000.0, 12000.0, 12000.0}, g},
      {"pulled by the car ahead", 0.9, {2000.0, 2000.0, 2000.0, 2000.0}, g},
      {"unequal forces", 1.1, {15000.0, 3000.0, 12000.0, 9000.0}, g},
      {"down a 1 in 40", 0.9 - g * i, {6000.0, 6500.0, 7000.0, 7500.0}, g * cos_theta},
      {"unbraked, pulled", -0.3, {0.0, 0.0, 0.0, 0.0}, g},
  }};
}

TEST(LoadTransfer, LoadsSumToTheNormalWeight) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const std::array<double, 4> q = wheelset_loads(defaults(), car(c.deceleration, c.forces, c.normal_gravity));
    EXPECT_NEAR(sum(q), 38500.0 * c.normal_gravity, 1e-6);
  }
}

// The whole car in pitch: the loads' moment balances the d'Alembert loads and
// the coupler force, for any heights and geometry.
TEST(LoadTransfer, WholeCarPitchBalance) {
  LoadTransferParams other = defaults();
  other.bogie_mass = 9000.0;
  other.body_cog_height = 1.8;
  other.coupler_height = 0.9;
  other.pivot_height = 0.6;
  for (const LoadTransferParams& p : {defaults(), other}) {
    for (const Case& c : cases()) {
      SCOPED_TRACE(c.name);
      const LoadTransferInputs in = car(c.deceleration, c.forces, c.normal_gravity);
      const std::array<double, 4> q = wheelset_loads(p, in);
      EXPECT_NEAR(load_moment(q), applied_moment(p, in), 1e-6);
    }
  }
}

// A coupler force pushing forward above the pivots (h_c > h_p) loads the front.
TEST(LoadTransfer, CouplerPushLoadsTheFront) {
  const LoadTransferParams p = defaults();
  const double F = 38500.0 * 0.9 / 4.0;
  const std::array<double, 4> balanced = wheelset_loads(p, car(0.9, {F, F, F, F}));
  const double extra = 4000.0;  // C = 16 kN: pushed by the car behind
  const std::array<double, 4> pushed = wheelset_loads(p, car(0.9, {F + extra, F + extra, F + extra, F + extra}));
  EXPECT_GT(pushed[0] + pushed[1], balanced[0] + balanced[1]);
  // Body pivots: ΔN_1 = C·(h_c − h_p)/L = 16000·0.25/16 = 250 N, shared by the
  // front bogie's two wheelsets.
  EXPECT_NEAR((pushed[0] + pushed[1]) - (balanced[0] + balanced[1]), 250.0, 1e-6);
  // Bogie: ΔP = 8 kN, (Q_1 − Q_2) changes by 2·8000·0.75/2.6.
  EXPECT_NEAR((pushed[0] - pushed[1]) - (balanced[0] - balanced[1]), 2.0 * 8000.0 * 0.75 / 2.6, 1e-6);
}

}  // namespace
}  // namespace labrador
