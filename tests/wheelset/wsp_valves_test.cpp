// WSP valves and air as fitted (wheelset/wsp_valves.hpp): each valve command's
// effect on the cylinder, and the air drawn, vented and recharged.
#include "wheelset/wsp_valves.hpp"

#include <gtest/gtest.h>

namespace labrador {
namespace {

constexpr double dt = 0.001;

TEST(WspValves, HoldKeepsThePressureAndMovesNoAir) {
  const WspValveParams p;
  AirSupplyState air = initial_air_supply(p);
  EXPECT_EQ(cylinder_update(p, WspValve::hold, 3e5, 2e5, dt, air), 2e5);
  EXPECT_EQ(air.air_used + air.air_dumped + air.air_released, 0.0);
  EXPECT_EQ(air.reservoir_pressure, p.reservoir_pressure);
}

TEST(WspValves, DumpVentsAtTheExhaustRateAndCountsTheAirAsFreeAir) {
  const WspValveParams p;
  AirSupplyState air = initial_air_supply(p);
  const double after = cylinder_update(p, WspValve::dump, 3e5, 2e5, dt, air);
  EXPECT_DOUBLE_EQ(after, 2e5 - p.exhaust_rate * dt);
  // Isothermal: V_cyl·Δp of gauge pressure is V_cyl·Δp/p_atm of free air.
  EXPECT_DOUBLE_EQ(air.air_dumped, p.cylinder_volume * p.exhaust_rate * dt / atmospheric_pressure);
  // Venting never goes below atmospheric.
  double pressure = 0.5 * p.exhaust_rate * dt;
  pressure = cylinder_update(p, WspValve::dump, 3e5, pressure, dt, air);
  EXPECT_EQ(pressure, 0.0);
}

TEST(WspValves, ApplyFillsAtTheFillRateFromTheReservoir) {
  const WspValveParams p;
  AirSupplyState air = initial_air_supply(p);
  const double after = cylinder_update(p, WspValve::apply, 3e5, 1e5, dt, air);
  EXPECT_DOUBLE_EQ(after, 1e5 + p.fill_rate * dt);
  // Boyle: what the cylinder gains the reservoir loses, scaled by the volumes.
  EXPECT_DOUBLE_EQ(air.reservoir_pressure,
                   p.reservoir_pressure - p.cylinder_volume / p.reservoir_volume * p.fill_rate * dt);
  EXPECT_DOUBLE_EQ(air.lowest_pressure, air.reservoir_pressure);
  // No overshoot of the target; a lower target is exhausted by the relay valve, not dumped.
  EXPECT_EQ(cylinder_update(p, WspValve::apply, 1.0001e5, 1e5, dt, air), 1.0001e5);
  EXPECT_EQ(cylinder_update(p, WspValve::apply, 0.5e5, 1e5, 1.0, air), 0.5e5);
  EXPECT_EQ(air.air_dumped, 0.0);
  EXPECT_DOUBLE_EQ(air.air_released, p.cylinder_volume * 0.5e5 / atmospheric_pressure);
}

TEST(WspValves, AnEmptyingReservoirLimitsTheCylinderToWhereTheyEqualise) {
  WspValveParams p;
  p.cylinder_volume = 0.01;
  p.reservoir_volume = 0.01;
  AirSupplyState air = initial_air_supply(p);
  air.reservoir_pressure = 2e5;
  double pressure = 0.0;
  for (int i = 0; i < 100000; ++i) pressure = cylinder_update(p, WspValve::apply, p.max_pressure, pressure, dt, air);
  // Equal volumes: they meet half way, well short of the 3.8 bar asked for.
  EXPECT_NEAR(pressure, 1e5, 1.0);
  EXPECT_NEAR(air.reservoir_pressure, 1e5, 1.0);
}

TEST(WspValves, TheReservoirRechargesToItsChargedPressureAndNoFurther) {
  const WspValveParams p;
  AirSupplyState air = initial_air_supply(p);
  air.reservoir_pressure = p.reservoir_pressure - 0.1e5;
  air_supply_update(p, 1.0, air);
  EXPECT_DOUBLE_EQ(air.reservoir_pressure, p.reservoir_pressure - 0.1e5 + p.charging_rate);
  for (int i = 0; i < 10; ++i) air_supply_update(p, 1.0, air);
  EXPECT_EQ(air.reservoir_pressure, p.reservoir_pressure);
  EXPECT_NEAR(air.air_charged, p.reservoir_volume * 0.1e5 / atmospheric_pressure, 1e-12);
}

TEST(WspValves, TheBrakeForceIsLinearAboveTheThresholdAndTheTargetItsInverse) {
  const WspValveParams p;
  const double k = 0.05;  // N/Pa
  EXPECT_EQ(cylinder_force(p, k, p.threshold_pressure * 0.5), 0.0);
  const double force = 8000.0;
  EXPECT_DOUBLE_EQ(cylinder_force(p, k, valve_target_pressure(p, k, force)), force);
  EXPECT_EQ(valve_target_pressure(p, k, 0.0), 0.0);
  EXPECT_EQ(valve_target_pressure(p, k, 1e9), p.max_pressure);
}

}  // namespace
}  // namespace labrador
