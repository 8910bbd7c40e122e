#include "wheelset/wheelset.hpp"

#include <cmath>

namespace labrador {

WheelsetOutputs wheelset_step(const WheelsetModel& m, const WheelsetInputs& in, double dt, WheelsetState& s) noexcept {
  // §2.7: brake-cylinder torque follows the (already delayed) demand through the lag.
  s.friction_torque = friction_brake_lag(m.friction_brake_decay, s.friction_torque, in.friction_torque_demand);
  // §2.6: the dynamic brake follows its demand without delay.
  const double dynamic_torque = in.dynamic_torque_demand;
  const double total_torque = s.friction_torque + dynamic_torque;

  // §2.9 with §2.5: backward-Euler wheel update through the Polach contact.
  // Hertz: with the load the semi-axes grow as Q^(1/3), a/b (so c11) stays.
  ContactGeometry geometry = m.geometry;
  double max_pressure = m.max_pressure;
  if (in.load_ratio != 1.0) {
    const double scale = std::cbrt(in.load_ratio);
    geometry.a *= scale;
    geometry.b *= scale;
    max_pressure *= scale;
  }
  const double wheel_load = m.wheel_load * in.load_ratio;
  const WheelContact contact{in.adhesion, &geometry, m.shear_modulus, wheel_load, 2, m.min_reference_speed};
  // Start the solver from the creepage extrapolated from the last two steps.
  const double predicted = 2.0 * s.creepage - s.creepage_before;
  const WheelStep w = wheel_update(m.wheel, contact, in.train_speed, s.angular_speed, total_torque, dt, predicted);
  s.angular_speed = w.angular_speed;
  s.creepage_before = s.creepage;
  s.creepage = w.creepage;
  s.wheel_rail_force = w.wheel_rail_force;

  WheelsetOutputs out;
  out.wheel_rail_force = w.wheel_rail_force;
  out.creepage = w.creepage;
  out.adhesion = w.wheel_rail_force / (2.0 * wheel_load);
  out.friction_coefficient = w.friction_coefficient;
  out.locked = w.locked;
  // When the wheel is held, the transmitted torque is shared in proportion to demand.
  const double transmitted_fraction = total_torque > 0.0 ? w.brake_torque / total_torque : 0.0;
  out.friction_torque = s.friction_torque * transmitted_fraction;
  out.dynamic_torque = dynamic_torque * transmitted_fraction;
  // §3.9, eq. (14): heating by the adhesion actually transmitted (docs/model.md).
  out.temperature_rise = contact_temperature(m.thermal, max_pressure, std::abs(out.adhesion), geometry.a, in.train_speed,
                                        w.creepage);
  return out;
}

}  // namespace labrador
