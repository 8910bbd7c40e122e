#include "simulation/state.hpp"

namespace labrador {

State initial_state(const Model& m) {
  State s;
  s.position = m.initial_position;
  s.speed = m.initial_speed;
  s.wheelsets.resize(m.wheelsets.size());
  for (std::size_t j = 0; j < m.wheelsets.size(); ++j) {
    s.wheelsets[j].angular_speed = m.initial_speed / m.wheelsets[j].wheel.radius;
  }
  s.delay_line.assign(m.delay_line_size, 0.0);
  s.wsp.assign(m.channel_count, WspState{});
  s.reference_speed.assign(m.vehicles.size(), m.initial_speed);
  s.sampled_wheel_speed.assign(m.wheelsets.size(), m.initial_speed);
  s.sampled_reference_speed.assign(m.vehicles.size(), m.initial_speed);
  s.cylinder_pressure.assign(m.wheelsets.size(), 0.0);
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    s.radar.push_back(initial_radar(m.vehicles[vi].wsp.radar, m.initial_speed, vi));
  }
  s.air.reserve(m.vehicles.size());
  for (const VehicleModel& v : m.vehicles) s.air.push_back(initial_air_supply(v.wsp.valves));
  s.sanders.assign(m.sanders.size(), SanderState{});
  s.adhesion_map.origin = m.map_origin;
  s.adhesion_map.cells_per_metre = 1.0 / m.conditioning.resolution;
  s.adhesion_map.length = m.map_cells;
  s.adhesion_map.cells.reserve(m.map_cells);  // untouched until a wheelset writes there
  s.wsp_plugins.resize(m.channel_count);
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    const VehicleModel& v = m.vehicles[vi];
    for (std::size_t c = v.first_channel; v.wsp_plugin && c < v.first_channel + v.channel_count; ++c) {
      std::string error;
      if (!s.wsp_plugins.create(v.wsp_plugin, wsp_plugin_channel(m, vi, c), v.wsp.plugin_options, error)) {
        s.wsp_plugins.fail(error);
      }
    }
  }
  return s;
}

StepOutputs make_step_outputs(const Model& m) {
  StepOutputs o;
  const std::size_t n = m.wheelsets.size();
  o.vehicle_gradient.assign(m.vehicles.size(), 0.0);
  o.friction_force_demand.assign(n, 0.0);
  o.dynamic_force_demand.assign(n, 0.0);
  o.adhesion_segment.assign(n, 0);
  o.map_cell.assign(n, 0);
  o.rail_found.assign(n, RailConditioning{});
  o.rail_under.assign(n, RailConditioning{});
  o.adhesion_in.assign(n, 0.0);
  o.adhesion_out.assign(n, 0.0);
  // Static loads (no load transfer) are these throughout: load_stage leaves them.
  o.wheel_load.resize(n);
  for (std::size_t j = 0; j < n; ++j) o.wheel_load[j] = 2.0 * m.wheelsets[j].wheel_load;
  o.wsp_slide.assign(n, 0.0);
  o.sand_boost.assign(n, 0.0);
  o.vehicle_demand.assign(m.vehicles.size(), 0.0);
  o.cylinder_pressure.assign(n, 0.0);
  o.wheelsets.assign(n, WheelsetOutputs{});
  return o;
}

}  // namespace labrador
