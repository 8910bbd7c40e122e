#include "simulation/step.hpp"

#include <cmath>

#include "train/train.hpp"
#include "vehicle/vehicle.hpp"

namespace labrador {
namespace {

// §2.7: the friction demand reaches the brake cylinder after the dead time —
// the value written `length` steps ago in this wheelset's ring of slots.
double delayed_demand(const WheelsetModel& wm, std::uint64_t step_count, double demand, State& s) noexcept {
  if (wm.delay_length == 0) return demand;
  double& slot = s.delay_line[wm.delay_begin + static_cast<std::size_t>(step_count % wm.delay_length)];
  const double delayed = slot;
  slot = demand;
  return delayed;
}

}  // namespace

void environment_stage(const Model& m, const State& s, StepOutputs& out) noexcept {
  // §3.5: the driver's brake demand at this time and position.
  out.brake_demand = m.brake_demand.demand(s.time, s.position);
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    // eq. (4): gradient at the vehicle's geometric centre.
    out.vehicle_gradient[vi] = m.gradient.at(s.position - m.vehicles[vi].centre_offset);
  }
  for (std::size_t j = 0; j < m.wheelsets.size(); ++j) {
    // §2.1 item 5: incoming adhesion at the wheelset's own position.
    out.adhesion_segment[j] = m.adhesion.index_at(s.position - m.wheelsets[j].offset);
    out.adhesion_in[j] = m.adhesion.value(out.adhesion_segment[j]).mu0;
  }
}

StepResult step(const Model& m, State& s, StepOutputs& out) noexcept {
  const double dt = m.time_step;
  const double v = s.speed;

  // §2.1 environment layer.
  environment_stage(m, s, out);

  double wheel_rail_force = 0.0;
  double gradient_force_sum = 0.0;
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    const VehicleModel& vm = m.vehicles[vi];
    // eq. (13).
    gradient_force_sum += gradient_force(vm.mass, out.vehicle_gradient[vi]);

    // §2.2: allocation by mass; §2.3: equal share per wheelset.
    const double wheelset_demand = out.brake_demand * vm.brake_mass / static_cast<double>(vm.wheelset_count);
    for (std::size_t j = vm.first_wheelset; j < vm.first_wheelset + vm.wheelset_count; ++j) {
      const WheelsetModel& wm = m.wheelsets[j];
      const BrakeSplit split = split_brake_demand(vm.dynamic_brake, wm.dynamic_brake_share, wheelset_demand, v);
      out.friction_force_demand[j] = split.friction_force;
      out.dynamic_force_demand[j] = split.dynamic_force;

      // §2.4: the wheelset with its brakes, wheel and contact patch.
      const double R = wm.wheel.radius;
      const WheelsetInputs in{v, delayed_demand(wm, s.step_count, split.friction_force * R, s),
                              split.dynamic_force * R, &m.adhesion.value(out.adhesion_segment[j])};
      out.wheelsets[j] = wheelset_step(wm, in, dt, s.wheelsets[j]);
      wheel_rail_force += out.wheelsets[j].wheel_rail_force;
    }
  }

  // eq. (12) and eq. (5): the train's acceleration.
  out.drag = davis_drag(m.davis, v);
  out.gradient_force = gradient_force_sum;
  const double a = -(out.drag + gradient_force_sum + wheel_rail_force) / m.mass;
  out.acceleration = a;

  StepResult result;
  double v_next = v + a * dt;
  if (v_next <= 0.0 && a < 0.0) {
    // Standstill within the step: ẋ is linear over it, so it reaches 0 at
    // fraction v/(v − v_next) and the distance is the triangle under it.
    result.status = StepStatus::standstill;
    result.step_fraction = v / (v - v_next);
    v_next = 0.0;
  }
  const double h = result.step_fraction * dt;
  s.position += 0.5 * (v + v_next) * h;
  s.speed = v_next;
  s.time += h;
  ++s.step_count;

  // A run never goes on with NaN: name what went wrong and where.
  if (!std::isfinite(s.speed) || !std::isfinite(s.position)) {
    result.status = StepStatus::non_finite;
    result.quantity = !std::isfinite(wheel_rail_force) ? "wheel-rail force" : "train speed";
  }
  for (std::size_t j = 0; j < m.wheelsets.size(); ++j) {
    if (!std::isfinite(s.wheelsets[j].angular_speed)) {
      result = {StepStatus::non_finite, result.step_fraction, "wheel angular speed", j};
      break;
    }
    if (!std::isfinite(out.wheelsets[j].wheel_rail_force)) {
      result = {StepStatus::non_finite, result.step_fraction, "wheel-rail force", j};
      break;
    }
  }
  return result;
}

}  // namespace labrador
