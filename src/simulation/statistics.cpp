#include "simulation/statistics.hpp"

#include <algorithm>
#include <cmath>

#include "train/train.hpp"

namespace labrador {

double kinetic_energy(const Model& m, const State& s) noexcept {
  double e = 0.5 * m.mass * s.speed * s.speed;
  for (std::size_t j = 0; j < m.wheelsets.size(); ++j) {
    const double w = s.wheelsets[j].angular_speed;
    e += 0.5 * m.wheelsets[j].wheel.inertia * w * w;
  }
  return e;
}

double energy_balance_residual(const Model& m, const State& final_state, const RunStatistics& r) noexcept {
  const EnergyPowers& w = r.energy.work;
  const double dissipated = w.friction_brake + w.dynamic_brake + w.drag + w.gradient + w.slip;
  return r.energy.initial_kinetic - kinetic_energy(m, final_state) - dissipated;
}

RunStatistics make_statistics(const Model& m, const State& initial) {
  RunStatistics r;
  r.wheelsets.assign(m.wheelsets.size(), WheelsetStatistics{});
  r.energy.initial_kinetic = kinetic_energy(m, initial);
  // Powers at t = 0: wheels roll freely and the brakes are off.
  const double v = initial.speed;
  r.energy.power.drag = davis_drag(m.davis, v) * v;
  for (const VehicleModel& vm : m.vehicles) {
    r.energy.power.gradient += gradient_force(vm.mass, m.gradient.at(initial.position - vm.centre_offset)) * v;
  }
  return r;
}

void statistics_update(const Model& m, const State& s, const StepOutputs& o, double h, RunStatistics& r) noexcept {
  EnergyPowers p;
  const double v = s.speed;
  p.drag = davis_drag(m.davis, v) * v;
  p.gradient = o.gradient_force * v;
  for (std::size_t j = 0; j < m.wheelsets.size(); ++j) {
    const WheelsetOutputs& w = o.wheelsets[j];
    const double omega = s.wheelsets[j].angular_speed;
    p.friction_brake += w.friction_torque * omega;
    p.dynamic_brake += w.dynamic_torque * omega;
    p.slip += w.wheel_rail_force * (v - omega * m.wheelsets[j].wheel.radius);

    WheelsetStatistics& ws = r.wheelsets[j];
    const double creepage = std::abs(w.creepage);
    ws.max_creepage = std::max(ws.max_creepage, creepage);
    ws.max_temperature_rise = std::max(ws.max_temperature_rise, w.temperature_rise);
    if (creepage > m.slide_creepage) {
      ws.slide_time += h;
      ws.slide_distance += v * h;
      ws.slide_energy += std::abs(w.wheel_rail_force * (v - omega * m.wheelsets[j].wheel.radius)) * h;
    }
    if (m.rail_temperature + w.temperature_rise > m.wheelsets[j].thermal.austenitising_temperature) {
      ws.austenitising_time += h;
    }
    if (w.locked) {
      ws.locked_time += h;
      ws.current_lock += h;
      ws.longest_lock = std::max(ws.longest_lock, ws.current_lock);
    } else {
      ws.current_lock = 0.0;
    }
  }
  // Trapezoidal rule on each power.
  EnergyPowers& work = r.energy.work;
  const EnergyPowers& q = r.energy.power;
  work.friction_brake += 0.5 * h * (q.friction_brake + p.friction_brake);
  work.dynamic_brake += 0.5 * h * (q.dynamic_brake + p.dynamic_brake);
  work.drag += 0.5 * h * (q.drag + p.drag);
  work.gradient += 0.5 * h * (q.gradient + p.gradient);
  work.slip += 0.5 * h * (q.slip + p.slip);
  r.energy.power = p;
}

}  // namespace labrador
