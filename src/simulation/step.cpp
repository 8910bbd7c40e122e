#include "simulation/step.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>

#include "core/constants.hpp"
#include "train/train.hpp"
#include "vehicle/blending.hpp"
#include "vehicle/load_transfer.hpp"
#include "wheelset/lanes.hpp"
#include "wheelset/sander.hpp"
#include "wheelset/wsp.hpp"

namespace labrador {
namespace {

// §2.7: the friction demand reaches the brake cylinder after the dead time —
// the value written `length` steps ago in this wheelset's ring of slots.
double delayed_demand(const WheelsetModel& wm, double demand, WheelsetState& ws, State& s) noexcept {
  if (wm.delay_length == 0) return demand;
  double& slot = s.delay_line[wm.delay_begin + ws.delay_slot];
  ws.delay_slot = ws.delay_slot + 1 == wm.delay_length ? 0 : ws.delay_slot + 1;
  const double delayed = slot;
  slot = demand;
  return delayed;
}

// A wheelset's speed as its WSP measures it: ωR with the error of the
// diameter it is set up with (EN 15595 §5.1.6; a scale of exactly 1 without).
double measured_wheel_speed(const WheelsetModel& wm, const WheelsetState& ws) noexcept {
  return ws.angular_speed * wm.wheel.radius * wm.wsp_speed_scale;
}

// The fastest wheel of wheelsets [first, first + count) as the WSP measures it.
double fastest_wheel(const Model& m, const State& s, std::size_t first, std::size_t count) noexcept {
  double fastest = 0.0;
  for (std::size_t j = first; j < first + count; ++j) {
    fastest = std::max(fastest, measured_wheel_speed(m.wheelsets[j], s.wheelsets[j]));
  }
  return fastest;
}

// §3.6: the train speed as each vehicle's WSP knows it — true, estimated
// from the wheel speeds of the last step (its own vehicle's, or the whole
// train's), or a radar's reading (docs/wsp.md §2.6), the vehicle's estimate
// where the radar has dropped out.
void reference_speed_stage(const Model& m, State& s, double dt) noexcept {
  double train_fastest = -1.0;  // computed once, for the first vehicle that needs it
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    const VehicleModel& vm = m.vehicles[vi];
    if (vm.wsp.reference == WspReference::true_speed) {
      s.reference_speed[vi] = s.speed;
      continue;
    }
    if (vm.wsp.reference == WspReference::radar) {
      radar_update(vm.wsp.radar, s.speed, s.acceleration, dt, s.radar[vi]);
      if (s.radar[vi].valid) {
        s.reference_speed[vi] = s.radar[vi].reading;
        continue;
      }
    }
    double fastest = 0.0;
    if (vm.wsp.reference == WspReference::train) {
      if (train_fastest < 0.0) train_fastest = fastest_wheel(m, s, 0, m.wheelsets.size());
      fastest = train_fastest;
    } else {
      fastest = fastest_wheel(m, s, vm.first_wheelset, vm.wheelset_count);
    }
    s.reference_speed[vi] = estimated_reference_speed(vm.wsp, s.reference_speed[vi], fastest, dt);
  }
}

// labrador/wsp_controller.h: the sample of the plug-in channel whose first
// wheelset is `first`, and its command, through the plug-in's function
// pointer. Apart from wsp_stage, whose loop the built-in controllers run.
[[gnu::noinline]] WspValve plugin_sample(const Model& m, std::size_t vi, std::size_t first, double period,
                                         double reference_acceleration, State& s, const StepOutputs& out) noexcept {
  const VehicleModel& vm = m.vehicles[vi];
  const std::size_t c = m.wheelsets[first].wsp_channel;
  const std::size_t end = vm.first_wheelset + vm.wheelset_count;
  labrador_wsp_sample in{};
  in.time = s.time;
  in.reference_speed = s.reference_speed[vi];
  in.reference_acceleration = reference_acceleration;
  in.brake_demand = out.brake_demand;
  for (std::size_t j = first; j < end && m.wheelsets[j].wsp_channel == c && j - first < LABRADOR_WSP_MAX_WHEELSETS;
       ++j) {
    const double wheel_speed = measured_wheel_speed(m.wheelsets[j], s.wheelsets[j]);
    in.wheel_speed[in.wheelset_count] = wheel_speed;
    in.wheel_acceleration[in.wheelset_count] = (wheel_speed - s.sampled_wheel_speed[j]) / period;
    in.friction_demand[in.wheelset_count] = out.friction_force_demand[j];  // the last step's: allocation comes after
    ++in.wheelset_count;
  }
  return wsp_plugin_sample(*vm.wsp_plugin, vm.wsp.plugin_budget, c, in, s.wsp_plugins);
}

// §2.7, §3.6: each WSP channel samples the largest slide and wheel
// acceleration of its wheelsets (and, for the library's controllers, the
// deceleration beyond the reference's and the adhesion force estimated from
// the last step's brake torques and the wheels' acceleration, docs/wsp.md §3).
void wsp_stage(const Model& m, State& s, StepOutputs& out) noexcept {
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    const VehicleModel& vm = m.vehicles[vi];
    const std::size_t end = vm.first_wheelset + vm.wheelset_count;
    for (std::size_t j = vm.first_wheelset; j < end; ++j) {
      out.wsp_slide[j] = wsp_slide(s.reference_speed[vi], measured_wheel_speed(m.wheelsets[j], s.wheelsets[j]));
    }
    if (s.step_count % vm.wsp_sample_steps != 0) continue;
    const double period = static_cast<double>(vm.wsp_sample_steps) * m.time_step;
    // A radar's readings are noisy: their filtered rate (wsp_radar.hpp), not their difference.
    const bool radar = vm.wsp.reference == WspReference::radar && s.radar[vi].valid;
    const double reference_acceleration =
        radar ? s.radar[vi].rate : (s.reference_speed[vi] - s.sampled_reference_speed[vi]) / period;
    s.sampled_reference_speed[vi] = s.reference_speed[vi];
    // A channel's wheelsets follow one another (one per wheelset or per
    // bogie, compile.cpp), and every channel has some: one pass over them.
    const bool plugin = vm.wsp_plugin && vm.wsp.enabled;
    for (std::size_t j = vm.first_wheelset; j < end;) {
      const std::size_t c = m.wheelsets[j].wsp_channel;
      WspSample x{-1.0, -1e9, -1e9, 0.0, s.reference_speed[vi]};
      // Before the loop below moves the sampled wheel speeds on.
      if (plugin) x.plugin_command = plugin_sample(m, vi, j, period, reference_acceleration, s, out);
      for (; j < end && m.wheelsets[j].wsp_channel == c; ++j) {
        const WheelsetModel& wm = m.wheelsets[j];
        const double wheel_speed = measured_wheel_speed(wm, s.wheelsets[j]);
        const double acceleration = (wheel_speed - s.sampled_wheel_speed[j]) / period;
        x.slide = std::max(x.slide, out.wsp_slide[j]);
        x.wheel_acceleration = std::max(x.wheel_acceleration, acceleration);
        x.excess_deceleration = std::max(x.excess_deceleration, reference_acceleration - acceleration);
        // J·ω̇ = F·R − T: the adhesion force the wheel's motion implies.
        const WheelsetOutputs& w = out.wheelsets[j];
        const double R = wm.wheel.radius;
        x.adhesion_force += (w.friction_torque + w.dynamic_torque) / R + wm.wheel.inertia * acceleration / (R * R);
        s.sampled_wheel_speed[j] = wheel_speed;
      }
      wsp_channel_update(vm.wsp, x, period, s.wsp[c]);
    }
  }
}

// docs/wsp.md §2: each vehicle's supply reservoir recharges.
void air_supply_stage(const Model& m, State& s) noexcept {
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    const WspValveParams& valves = m.vehicles[vi].wsp.valves;
    if (valves.enabled) air_supply_update(valves, m.time_step, s.air[vi]);
  }
}

// §2.3: wheel loads from the pitch balance of the last step; static loads
// stay as make_step_outputs set them.
void load_stage(const Model& m, const State& s, StepOutputs& out) noexcept {
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    const VehicleModel& vm = m.vehicles[vi];
    const std::size_t first = vm.first_wheelset;
    if (!vm.load_transfer.enabled) continue;
    const double i = out.vehicle_gradient[vi];
    LoadTransferInputs in;
    in.mass = vm.mass;
    in.normal_gravity = standard_gravity / std::sqrt(1.0 + i * i);
    in.deceleration = -(s.acceleration + standard_gravity * i);
    for (std::size_t k = 0; k < 4; ++k) in.wheel_rail_force[k] = s.wheelsets[first + k].wheel_rail_force;
    in.bogie_spacing = vm.bogie_spacing;
    in.wheelbase = vm.wheelbase;
    const std::array<double, 4> loads = wheelset_loads(vm.load_transfer, in);
    for (std::size_t k = 0; k < 4; ++k) out.wheel_load[first + k] = loads[k];
  }
}

bool vehicle_releasing(const State& s, const VehicleModel& vm) noexcept {
  for (std::size_t c = vm.first_channel; c < vm.first_channel + vm.channel_count; ++c) {
    if (s.wsp[c].command != WspValve::apply) return true;
  }
  return false;
}

// §2.2 item 3: the driver's demand as brake force asked of each vehicle.
void allocation_stage(const Model& m, const State& s, StepOutputs& out) noexcept {
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    out.vehicle_demand[vi] = out.brake_demand * m.vehicles[vi].brake_mass;
  }
  if (m.allocation.strategy != DemandAllocation::compensate_wsp) return;
  double lost = 0.0;
  double quiet = 0.0;
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    (vehicle_releasing(s, m.vehicles[vi]) ? lost : quiet) += out.vehicle_demand[vi];
  }
  if (lost == 0.0 || quiet == 0.0) return;
  const double factor = std::min(m.allocation.max_compensation, 1.0 + lost / quiet);
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    if (!vehicle_releasing(s, m.vehicles[vi])) out.vehicle_demand[vi] *= factor;
  }
}

// Largest dynamic brake force wheelset j, of a vehicle with dynamic brake
// `db` fitted, can give now [N].
double dynamic_available(const Model& m, const State& s, const DynamicBrakeParams& db, std::size_t j,
                         double speed) noexcept {
  const WheelsetModel& wm = m.wheelsets[j];
  if (wm.dynamic_brake_share == 0.0 || s.wsp[wm.wsp_channel].dynamic_brake_isolated) return 0.0;
  return wm.dynamic_brake_share * db.max_force * dynamic_brake_effort_fraction(db, speed);
}

// §3.8: blending of each vehicle's demand into dynamic and friction force per wheelset.
void blending_stage(const Model& m, const State& s, StepOutputs& out) noexcept {
  const BlendingScope scope = m.blending.scope;
  double train_demand = 0.0;
  double train_available = 0.0;
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    const VehicleModel& vm = m.vehicles[vi];
    const double speed = s.reference_speed[vi];
    const double fraction = blending_fraction(m.blending, speed);
    const double n = static_cast<double>(vm.wheelset_count);
    const double vehicle_demand = out.vehicle_demand[vi];
    double vehicle_available = 0.0;
    for (std::size_t j = vm.first_wheelset; j < vm.first_wheelset + vm.wheelset_count; ++j) {
      const double available = vm.dynamic_brake.enabled ? dynamic_available(m, s, vm.dynamic_brake, j, speed) : 0.0;
      out.dynamic_force_demand[j] = available;  // provisional: what it could give
      vehicle_available += available;
    }
    train_demand += vehicle_demand;
    train_available += vehicle_available;
    if (scope == BlendingScope::train) continue;
    const double vehicle_dynamic = std::min(fraction * vehicle_demand, vehicle_available);
    const double wheelset_demand = vehicle_demand / n;
    for (std::size_t j = vm.first_wheelset; j < vm.first_wheelset + vm.wheelset_count; ++j) {
      double& dynamic = out.dynamic_force_demand[j];
      if (scope == BlendingScope::wheelset) {
        dynamic = std::min(fraction * wheelset_demand, dynamic);
        out.friction_force_demand[j] = wheelset_demand - dynamic;
      } else {
        dynamic = vehicle_available > 0.0 ? vehicle_dynamic * dynamic / vehicle_available : 0.0;
        out.friction_force_demand[j] = (vehicle_demand - vehicle_dynamic) / n;
      }
    }
  }
  if (scope != BlendingScope::train) return;
  const double fraction = blending_fraction(m.blending, s.reference_speed[0]);
  const double train_dynamic = std::min(fraction * train_demand, train_available);
  const double friction_share = train_demand > 0.0 ? (train_demand - train_dynamic) / train_demand : 0.0;
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    const VehicleModel& vm = m.vehicles[vi];
    const double n = static_cast<double>(vm.wheelset_count);
    for (std::size_t j = vm.first_wheelset; j < vm.first_wheelset + vm.wheelset_count; ++j) {
      double& dynamic = out.dynamic_force_demand[j];
      dynamic = train_available > 0.0 ? train_dynamic * dynamic / train_available : 0.0;
      out.friction_force_demand[j] = friction_share * out.vehicle_demand[vi] / n;
    }
  }
}

// §2.1: what the environment layer provides at the state's time and place.
void environment_stage(const Model& m, const State& s, StepOutputs& out) noexcept {
  // §3.5: the driver's brake demand at this time and position.
  out.brake_demand = m.brake_demand.demand(s.time, s.position);
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    // eq. (4): gradient at the vehicle's geometric centre.
    out.vehicle_gradient[vi] = m.gradient.at(s.position - m.vehicles[vi].centre_offset);
  }
  for (std::size_t j = 0; j < m.wheelsets.size(); ++j) {
    // §2.1 item 5: incoming adhesion at the wheelset's own position: the base
    // condition and what the wheelsets ahead left on the rail head.
    const double x = s.position - m.wheelsets[j].offset;
    out.adhesion_segment[j] = m.adhesion.index_at(x, out.adhesion_segment[j]);
    out.map_cell[j] = s.adhesion_map.index(x);
    out.rail_found[j] = s.adhesion_map.read_cell(out.map_cell[j]);
    out.adhesion_in[j] =
        conditioned_mu0(m.conditioning, m.adhesion.value(out.adhesion_segment[j]).mu0, out.rail_found[j]);
  }
}

// Per wheelset, what its step takes (§2.4): §2.8 the sander, on request of
// the WSP & FB module, lays sand just ahead of its wheelset (Lawton's boost,
// or the sand it entrains onto each rail head); §2.7 the demand's dead time, then the WSP
// release at the cylinder. With `constants` false, only the fields that each
// step gives (wheelset_step_lanes), for lanes that have the model's already.
template <bool constants = true>
[[gnu::always_inline]] inline WheelsetLanes<double> wheelset_inputs(const Model& m, const ExternalInputs& external,
                                                                    std::size_t j, State& s,
                                                                    StepOutputs& out) noexcept {
  const double dt = m.time_step;
  const double v = s.speed;
  const WheelsetModel& wm = m.wheelsets[j];
  const WspState& wsp = s.wsp[wm.wsp_channel];
  SanderOutputs sand;
  double entrained = 0.0;
  if (wm.sander >= 0) {
    const auto k = static_cast<std::size_t>(wm.sander);
    const bool request = external_input(external.sanding_request, k).value_or(wsp.sanding_request);
    sand = sander_update(m.sanders[k].params, {request, out.brake_demand, v}, dt, s.sanders[k]);
    entrained = rail_head_sand(m.sanders[k].params, sand.rate, v);
  }
  const RailConditioning& found = out.rail_found[j];
  AdhesionCondition adhesion = m.adhesion.value(out.adhesion_segment[j]);
  out.rail_under[j] = with_own_sand(m.conditioning, found, sand.boost, entrained, v > 0.0 ? 0.5 * sand.rate / v : 0.0);
  const double boost = own_sand_boost(m.conditioning, adhesion.mu0, found, out.rail_under[j], sand.boost);
  out.sand_boost[j] = boost;
  adhesion.mu0 = out.adhesion_in[j] + boost;
  out.adhesion_in[j] = adhesion.mu0;

  const double R = wm.wheel.radius;
  const double delayed = delayed_demand(wm, out.friction_force_demand[j] * R, s.wheelsets[j], s);
  const std::optional<bool> release = external_input(external.wsp_release, j);
  const WspValve command = release ? (*release ? WspValve::dump : WspValve::apply) : wsp.command;
  double target = command == WspValve::dump   ? 0.0
                  : command == WspValve::hold ? s.wheelsets[j].friction_torque
                                              : delayed;
  const VehicleModel& vm = m.vehicles[static_cast<std::size_t>(wm.vehicle)];
  if (vm.wsp.valves.enabled) {
    // docs/wsp.md §2: the valve pair on the cylinder, the cylinder on the brake.
    const WspValveParams& valves = vm.wsp.valves;
    const double k = vm.valve_force_per_pressure;
    double& pressure = s.cylinder_pressure[j];
    pressure = cylinder_update(valves, command, valve_target_pressure(valves, k, delayed / R), pressure, dt,
                               s.air[static_cast<std::size_t>(wm.vehicle)]);
    out.cylinder_pressure[j] = pressure;
    target = cylinder_force(valves, k, pressure) * R;
  }
  const WheelsetInputs in{v, target, out.dynamic_force_demand[j] * R, &adhesion,
                          out.wheel_load[j] / (2.0 * wm.wheel_load)};
  if constexpr (constants) {
    return wheelset_lanes(wm, in, s.wheelsets[j]);
  } else {
    return wheelset_step_lanes(in, s.wheelsets[j]);
  }
}

// §2.4 for every wheelset, one at a time. Returns Σ n·F, the train's braking
// force from the rails [N].
double wheelsets_stage(const Model& m, const ExternalInputs& external, State& s, StepOutputs& out) noexcept {
  double wheel_rail_force = 0.0;
  for (std::size_t j = 0; j < m.wheelsets.size(); ++j) {
    WheelsetLanes<double> w = wheelset_inputs(m, external, j, s, out);
    out.wheelsets[j] = wheelset_step(w, m.polach_kernel, m.time_step, m.creepage_tolerance);
    store_state(w, out.wheelsets[j], 0, s.wheelsets[j]);
    wheel_rail_force += out.wheelsets[j].wheel_rail_force;
  }
  return wheel_rail_force;
}

// The lanes of the batch of wheelsets from `first`: with static loads the
// model's constants come whole from its WheelsetBatch and each wheelset gives
// only what changes (zip_step_fields); otherwise each gives every field.
template <bool static_loads>
[[gnu::always_inline]] inline WheelsetLanes<lanes::Lanes> batch_inputs(const Model& m, const ExternalInputs& external,
                                                                       std::size_t first, std::size_t count, State& s,
                                                                       StepOutputs& out) noexcept {
  constexpr std::size_t W = lanes::lane_width;
  WheelsetLanes<lanes::Lanes> batch;
  if constexpr (static_loads) {
    const double* constant = m.wheelset_batches[first / W].constants.data();
    zip_constant_fields(batch, batch, [&constant](lanes::Lanes& lane, lanes::Lanes&) {
      lane = lanes::load(constant);
      constant += W;
    });
  }
  WheelsetLanes<double> one;
  for (std::size_t i = 0; i < W; ++i) {
    if (i < count) one = wheelset_inputs<!static_loads>(m, external, first + i, s, out);
    const auto put = [i](lanes::Lanes& lane, double x) { lane[i] = x; };
    if constexpr (static_loads) {
      zip_step_fields(batch, one, put);
    } else {
      zip_fields(batch, one, put);
    }
  }
  return batch;
}

// The same, four side by side (wheelset/lanes.hpp), on a processor with AVX2
// (Model::lane_width); a last batch that is not full repeats its last
// wheelset in the lanes left over. Each lane gets what its wheelset alone
// would, so the sum is the same too.
__attribute__((target("avx2"))) double wheelsets_avx2(const Model& m, const ExternalInputs& external, State& s,
                                                      StepOutputs& out) noexcept {
  double wheel_rail_force = 0.0;
  const std::size_t n = m.wheelsets.size();
  constexpr std::size_t W = lanes::lane_width;
  for (std::size_t first = 0; first < n; first += W) {
    const std::size_t count = std::min(W, n - first);
    WheelsetLanes<lanes::Lanes> batch = m.wheelset_batches[first / W].static_loads
                                            ? batch_inputs<true>(m, external, first, count, s, out)
                                            : batch_inputs<false>(m, external, first, count, s, out);
    const BasicWheelsetOutputs<lanes::Lanes> results =
        wheelset_step(batch, m.polach_kernel, m.time_step, m.creepage_tolerance);
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t j = first + i;
      store_state(batch, results, i, s.wheelsets[j]);
      zip_fields(out.wheelsets[j], results,
                 [i](auto& x, const auto& lane) { x = static_cast<std::remove_reference_t<decltype(x)>>(lane[i]); });
      wheel_rail_force += out.wheelsets[j].wheel_rail_force;
    }
  }
  return wheel_rail_force;
}

}  // namespace

void initial_outputs(const Model& m, const State& s, StepOutputs& out) noexcept {
  environment_stage(m, s, out);
  load_stage(m, s, out);
}

StepResult step(const Model& m, const ExternalInputs& external, State& s, StepOutputs& out) noexcept {
  const double dt = m.time_step;
  const double v = s.speed;

  // §2.1 environment layer; §3.6 the WSP's view of speed and slide; §2.3 loads.
  environment_stage(m, s, out);
  if (external.brake_demand) out.brake_demand = *external.brake_demand;  // external_inputs.hpp
  reference_speed_stage(m, s, dt);
  wsp_stage(m, s, out);
  air_supply_stage(m, s);
  load_stage(m, s, out);
  // §2.2 train: demand per vehicle; §2.3/§3.8 vehicles: dynamic and friction per wheelset.
  allocation_stage(m, s, out);
  blending_stage(m, s, out);
  for (std::size_t j = 0; j < external.friction_force_demand.size(); ++j) {
    if (external.friction_force_demand[j]) out.friction_force_demand[j] = *external.friction_force_demand[j];
  }

  double gradient_force_sum = 0.0;
  for (std::size_t vi = 0; vi < m.vehicles.size(); ++vi) {
    gradient_force_sum += gradient_force(m.vehicles[vi].mass, out.vehicle_gradient[vi]);  // eq. (13)
  }
  // §2.4: the wheelsets with their brakes, wheels and contact patches.
  const double wheel_rail_force =
      m.lane_width == lanes::lane_width ? wheelsets_avx2(m, external, s, out) : wheelsets_stage(m, external, s, out);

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
  s.acceleration = a;
  s.time += h;
  ++s.step_count;

  // §2.1 item 4: each contact patch leaves its conditioning on the cells it
  // has passed. On the way, `finite` gathers 0·ω and 0·F of every wheelset:
  // 0 while they are finite, NaN once one is not.
  const bool recovery = m.conditioning.recovery == RecoveryLaw::dissipated_energy;
  const std::size_t n = m.wheelsets.size();
  double finite = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const WheelsetModel& wm = m.wheelsets[j];
    const WheelsetOutputs& w = out.wheelsets[j];
    const double omega = s.wheelsets[j].angular_speed;
    finite += 0.0 * omega + 0.0 * w.wheel_rail_force;
    // Only the recovery law uses the slip energy: no division without it.
    const double slip_speed = std::abs(v - omega * wm.wheel.radius);
    const double slip_energy_per_metre = recovery && v > 0.0 ? std::abs(w.wheel_rail_force) * slip_speed / v : 0.0;
    const RailConditioning left = conditioning_left_behind(m.conditioning, out.rail_under[j], slip_energy_per_metre);
    out.adhesion_out[j] = conditioned_mu0(m.conditioning, m.adhesion.value(out.adhesion_segment[j]).mu0, left);
    s.adhesion_map.write_cells(out.map_cell[j], s.adhesion_map.index(s.position - wm.offset), left);
  }

  // A run never goes on with NaN: name what went wrong and where.
  if (!std::isfinite(s.speed) || !std::isfinite(s.position)) {
    result.status = StepStatus::non_finite;
    result.quantity = !std::isfinite(wheel_rail_force) ? "wheel-rail force" : "train speed";
  }
  for (std::size_t j = 0; std::isnan(finite) && j < n; ++j) {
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
