// Tests for wheelset/wheel (the backward-Euler wheel solver, §2.9) and
// wheelset/wheelset (one wheelset step, §2.4) on their own, without the
// scenario loader: lock, unlock, recovery from full slide, and the bracket
// holding the wheel at ω = 0 rather than turning it backwards.
#include <gtest/gtest.h>

#include <cmath>

#include "environment/adhesion_condition.hpp"
#include "wheelset/wheel.hpp"
#include "wheelset/wheelset.hpp"

namespace labrador {
namespace {

// docs/sources.md §2.3: 60 kN per wheel, Hertz ellipse of a 0.84 m wheel on a 300 mm crown.
constexpr double Q = 60e3;
constexpr ContactGeometry geometry{.a = 5.78e-3, .b = 4.62e-3, .c11 = 4.45};
constexpr double V = 20.0;  // train speed, held over every step [m/s]
constexpr double dt = 5e-3;
const WheelParams wheel{};  // R = 0.42 m, J = 90 kg·m²
// Wet shape at μ0 = 0.05: low adhesion, where a brake can lock the wheel.
const AdhesionCondition low{0.05, 0.40, 0.20, 0.30, 0.10};
constexpr double G = 8.4e10;  // shear modulus of steel [Pa]
const WheelContact contact{&low, polach_scale(geometry, G, Q), 2, 0.01};

// The torque the rail can give the wheelset at its adhesion peak [N·m].
double peak_torque() { return 2.0 * polach_peak_force(low, geometry, G, Q, V).force * wheel.radius; }

// g(ω) of the header: the backward-Euler torque balance that the step solves.
double residual(const WheelStep& w, double omega0, double brake_torque) {
  const double F = polach_creep_force(low, geometry, G, Q, w.creepage, V).force;
  return wheel.inertia * (w.angular_speed - omega0) / dt + brake_torque - 2.0 * F * wheel.radius;
}

TEST(WheelUpdate, AnUnbrakedWheelRollsFreely) {
  const WheelStep w = wheel_update(wheel, contact, V, V / wheel.radius, 0.0, dt, 0.0);
  EXPECT_FALSE(w.locked);
  EXPECT_NEAR(w.angular_speed, V / wheel.radius, 1e-9);
  EXPECT_NEAR(w.creepage, 0.0, 1e-9);
  EXPECT_NEAR(w.wheel_rail_force, 0.0, 1e-3);
}

TEST(WheelUpdate, ATurningWheelSolvesTheBackwardEulerBalance) {
  const double omega0 = V / wheel.radius;
  for (const double fraction : {0.3, 0.8, 1.5}) {
    const double brake = fraction * peak_torque();
    const WheelStep w = wheel_update(wheel, contact, V, omega0, brake, dt, 0.0);
    ASSERT_FALSE(w.locked) << fraction;
    EXPECT_EQ(w.brake_torque, brake) << "a turning wheel transmits the whole brake torque";
    // Converged to a creepage step of 1e-4 with the force corrected to first order.
    EXPECT_LT(std::abs(residual(w, omega0, brake)), 1e-3 * brake) << fraction;
    EXPECT_LT(w.angular_speed, omega0) << "the brake slows the wheel";
  }
}

TEST(WheelUpdate, ABrakeStrongerThanTheRailLocksTheWheelAtZeroNeverBelow) {
  const double brake = 10.0 * peak_torque();
  double omega = V / wheel.radius;
  int locked_steps = 0;
  for (int step = 0; step < 400; ++step) {
    const WheelStep w = wheel_update(wheel, contact, V, omega, brake, dt, 0.5);
    ASSERT_GE(w.angular_speed, 0.0) << "step " << step << ": a brake never turns the wheel backwards";
    if (w.locked) {
      ++locked_steps;
      EXPECT_EQ(w.angular_speed, 0.0);
      EXPECT_DOUBLE_EQ(w.creepage, 1.0) << "full slide";
      // The static torque: what the rail and the wheel's momentum ask, no more than the brake.
      EXPECT_NEAR(w.brake_torque, w.wheel_rail_force * wheel.radius + wheel.inertia * omega / dt, 1e-6 * brake);
      EXPECT_LE(w.brake_torque, brake);
    }
    omega = w.angular_speed;
  }
  EXPECT_GT(locked_steps, 300) << "the wheel locks within a fraction of a second and stays locked";
}

TEST(WheelUpdate, AtStandstillTheBrakeHoldsTheWheelWithoutForce) {
  const WheelStep w = wheel_update(wheel, contact, 0.0, 0.0, 5e3, dt, 0.0);
  EXPECT_TRUE(w.locked);
  EXPECT_EQ(w.angular_speed, 0.0);
  EXPECT_EQ(w.creepage, 0.0);
  EXPECT_EQ(w.wheel_rail_force, 0.0);
  EXPECT_EQ(w.brake_torque, 0.0);
}

TEST(WheelUpdate, ALockedWheelUnlocksWhenTheBrakeIsReleasedAndRecoversFromFullSlide) {
  // Held at ω = 0 by the brake, then released to a fifth of the peak torque:
  // below what the rail gives in full slide, where friction has fallen.
  ASSERT_TRUE(wheel_update(wheel, contact, V, 0.0, 10.0 * peak_torque(), dt, 1.0).locked);
  const double brake = 0.2 * peak_torque();
  const PeakCreepForce peak = polach_peak_force(low, geometry, G, Q, V);
  double omega = 0.0;
  double creepage = 1.0;
  double previous = 1.0;
  for (int step = 0; step < 4000; ++step) {  // 20 s
    const WheelStep w = wheel_update(wheel, contact, V, omega, brake, dt, 2.0 * creepage - previous);
    ASSERT_FALSE(w.locked) << "step " << step << ": the rail turns the wheel again at once";
    previous = creepage;
    creepage = w.creepage;
    omega = w.angular_speed;
  }
  // Back on the stable side of the creep curve, where the rail balances the brake.
  EXPECT_LT(creepage, peak.creepage);
  EXPECT_GT(creepage, 0.0);
  EXPECT_NEAR(2.0 * polach_creep_force(low, geometry, G, Q, creepage, V).force * wheel.radius, brake, 1e-3 * brake);
}

// A wheelset of the test's contact, as compile() would give it.
WheelsetModel wheelset_model() {
  WheelsetModel m;
  m.wheel = wheel;
  m.friction_brake_decay = friction_brake_decay(m.friction_brake, dt);
  m.geometry = geometry;
  m.shear_modulus = G;
  m.polach = polach_scale(geometry, G, Q);
  m.min_reference_speed = contact.min_reference_speed;
  m.wheel_load = Q;
  m.temperature_scale = contact_temperature_scale(m.thermal, geometry, Q);
  return m;
}

TEST(WheelsetStep, ABrakeAppliedThroughItsLagLocksTheWheelsetAndHeatsTheContact) {
  const WheelsetModel m = wheelset_model();
  WheelsetState s;
  s.angular_speed = V / wheel.radius;
  const WheelsetInputs in{V, 10.0 * peak_torque(), 0.0, &low, 1.0};
  WheelsetOutputs out = wheelset_step(m, in, dt, s);
  EXPECT_GT(s.friction_torque, 0.0);
  EXPECT_LT(s.friction_torque, in.friction_torque_demand) << "the cylinder follows through its lag";
  for (int step = 0; step < 400 && !out.locked; ++step) out = wheelset_step(m, in, dt, s);
  ASSERT_TRUE(out.locked);
  EXPECT_EQ(s.angular_speed, 0.0);
  EXPECT_DOUBLE_EQ(out.creepage, 1.0);
  EXPECT_LE(out.friction_torque, s.friction_torque) << "a held wheel transmits only the static torque";
  EXPECT_GT(out.temperature_rise, 0.0) << "a sliding contact heats";
  EXPECT_NEAR(out.adhesion, out.wheel_rail_force / (2.0 * Q), 1e-12);
}

TEST(WheelsetStep, AHeldWheelSharesTheTransmittedTorqueInProportionToDemand) {
  const WheelsetModel m = wheelset_model();
  WheelsetState s;
  s.friction_torque = 6.0 * peak_torque();  // already applied
  const WheelsetInputs in{V, s.friction_torque, 3.0 * peak_torque(), &low, 1.0};
  const WheelsetOutputs out = wheelset_step(m, in, dt, s);
  ASSERT_TRUE(out.locked);
  EXPECT_NEAR(out.dynamic_torque / out.friction_torque, in.dynamic_torque_demand / s.friction_torque, 1e-12);
}

TEST(WheelsetStep, ReleasingTheBrakeUnlocksTheWheelsetAndItRollsAgain) {
  const WheelsetModel m = wheelset_model();
  WheelsetState s;
  s.friction_torque = 10.0 * peak_torque();
  const WheelsetInputs applied{V, s.friction_torque, 0.0, &low, 1.0};
  ASSERT_TRUE(wheelset_step(m, applied, dt, s).locked);

  const WheelsetInputs released{V, 0.0, 0.0, &low, 1.0};
  WheelsetOutputs out;
  for (int step = 0; step < 3000; ++step) out = wheelset_step(m, released, dt, s);  // 15 s
  EXPECT_FALSE(out.locked);
  EXPECT_LT(out.creepage, 1e-3) << "rolling again";
  EXPECT_NEAR(s.angular_speed, V / wheel.radius, 1e-2);
}

// Eq. (14)'s factor is compiled once at the static load; under load transfer
// the step must use the Hertz contact at the transferred load (P_m and a as
// Q^(1/3)), sliding or not.
TEST(WheelsetStep, ItsContactTemperatureIsEquation14AtTheTransferredLoad) {
  const WheelsetModel m = wheelset_model();
  for (const double ratio : {1.0, 0.7, 1.35}) {
    for (const double torque : {0.5 * peak_torque(), 10.0 * peak_torque()}) {
      WheelsetState s;
      s.angular_speed = V / wheel.radius;
      s.friction_torque = torque;
      const WheelsetOutputs out = wheelset_step(m, {V, torque, 0.0, &low, ratio}, dt, s);
      const double scale = std::cbrt(ratio);
      const double Pm = max_contact_pressure(Q * ratio, geometry.a * scale, geometry.b * scale);
      const double expected =
          contact_temperature(m.thermal, Pm, std::abs(out.adhesion), geometry.a * scale, V, out.creepage);
      SCOPED_TRACE("load ratio " + std::to_string(ratio) + ", torque " + std::to_string(torque));
      ASSERT_GT(expected, 0.0);
      EXPECT_NEAR(out.temperature_rise, expected, 1e-12 * expected);
    }
  }
}

}  // namespace
}  // namespace labrador
