// simulation/state.hpp — the state of one run, and what a step reports.
//
// State holds what is integrated (train position and speed, each wheelset's
// ω and brake-cylinder torque) and the dead-time delay line; StepOutputs holds
// what a step computes from it for recorders and statistics. Both are sized
// once from the Model, so stepping never allocates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "environment/adhesion_map.hpp"
#include "simulation/model.hpp"
#include "wheelset/sander.hpp"
#include "wheelset/wheelset.hpp"
#include "wheelset/wsp.hpp"
#include "wheelset/wsp_plugin.hpp"

namespace labrador {

struct State {
  double time = 0.0;          // t [s]
  double position = 0.0;      // x, leading wheelset [m]
  double speed = 0.0;         // ẋ [m/s]
  double acceleration = 0.0;  // ẍ of the last step, for the load transfer [m/s²]
  std::uint64_t step_count = 0;
  std::vector<WheelsetState> wheelsets;
  std::vector<double> delay_line;               // friction torque demands awaiting their dead time [N·m]
  std::vector<WspState> wsp;                    // per WSP channel
  std::vector<double> reference_speed;          // per vehicle: the WSP's train speed [m/s]
  std::vector<double> sampled_wheel_speed;      // per wheelset: ωR at the last WSP sample [m/s]
  std::vector<double> sampled_reference_speed;  // per vehicle: the reference at the last WSP sample [m/s]
  std::vector<RadarState> radar;                // per vehicle: its WSP's radar (wsp.reference = "radar")
  std::vector<double> cylinder_pressure;        // per wheelset, wsp.valves: brake-cylinder gauge pressure [Pa]
  std::vector<AirSupplyState> air;              // per vehicle, wsp.valves: its supply reservoir
  std::vector<SanderState> sanders;             // per fitted sander
  AdhesionMapState adhesion_map;                // what the wheelsets have left on the rail head
  WspPluginInstances wsp_plugins;               // per WSP channel, wsp.controller = "plugin": the plug-in's state
};

struct StepOutputs {
  double brake_demand = 0.0;                  // driver's demand [m/s²]
  double acceleration = 0.0;                  // ẍ, eq. (5) [m/s²]
  double drag = 0.0;                          // F_w, eq. (12) [N]
  double gradient_force = 0.0;                // Σ F_grad, eq. (13) [N]
  std::vector<double> vehicle_gradient;       // i at each vehicle centre [1]
  std::vector<double> friction_force_demand;  // per wheelset, at the rail [N]
  std::vector<double> dynamic_force_demand;   // per wheelset, at the rail [N]
  std::vector<std::size_t> adhesion_segment;  // incoming adhesion: segment of m.adhesion per wheelset
  std::vector<std::ptrdiff_t> map_cell;       // the adhesion map's cell at each wheelset (index(x))
  std::vector<RailConditioning> rail_found;   // map increments found at each wheelset
  std::vector<RailConditioning> rail_under;   // … with its own sander's sand (§2.8)
  std::vector<double> adhesion_in;            // μ0 of the incoming adhesion, sand and cleaning included [1]
  std::vector<double> adhesion_out;           // μ0 left behind [1]
  std::vector<double> wheel_load;             // normal load, both wheels [N]
  std::vector<double> wsp_slide;              // slide measured by its WSP channel [1]
  std::vector<double> sand_boost;             // its own sander's boost this step [1]
  std::vector<double> vehicle_demand;         // brake force asked of each vehicle [N]
  std::vector<double> cylinder_pressure;      // per wheelset, wsp.valves: after this step [Pa]
  std::vector<WheelsetOutputs> wheelsets;
};

// Initial conditions of paper §3.1: ẋ(0) = ẋ0, θ̇(0) = ẋ0/R, brakes released;
// each plug-in channel's create() (a refusal is a fault: wsp_plugin.hpp).
State initial_state(const Model& m);
StepOutputs make_step_outputs(const Model& m);

}  // namespace labrador
