#include "simulation/signals.hpp"

namespace labrador {
namespace {

using S = SignalScope;
using M = Model;
using St = State;
using O = StepOutputs;
using I = std::size_t;

// Per-step computation stays in step(); these only read what it produced.
constexpr Signal table[] = {
    {"position", "m", S::train, "Position x of the leading wheelset",
     [](const M&, const St& s, const O&, I) { return s.position; }},
    {"speed", "m/s", S::train, "Train speed ẋ", [](const M&, const St& s, const O&, I) { return s.speed; }},
    {"acceleration", "m/s^2", S::train, "Train acceleration ẍ, eq. (5)",
     [](const M&, const St&, const O& o, I) { return o.acceleration; }},
    {"brake_demand", "m/s^2", S::train, "Driver's brake demand (§3.5)",
     [](const M&, const St&, const O& o, I) { return o.brake_demand; }},
    {"drag", "N", S::train, "Davis drag F_w, eq. (12)", [](const M&, const St&, const O& o, I) { return o.drag; }},
    {"gradient_force", "N", S::train, "Gradient force Σ F_grad, eq. (13)",
     [](const M&, const St&, const O& o, I) { return o.gradient_force; }},
    {"gradient", "1", S::vehicle, "Gradient i at the vehicle centre, eq. (4)",
     [](const M&, const St&, const O& o, I i) { return o.vehicle_gradient[i]; }},
    {"reference_speed", "m/s", S::vehicle, "Train speed as the vehicle's WSP knows it (true or estimated)",
     [](const M&, const St& s, const O&, I i) { return s.reference_speed[i]; }},
    {"brake_force_demand", "N", S::vehicle, "Brake force asked of the vehicle by the train (§2.2 item 3)",
     [](const M&, const St&, const O& o, I i) { return o.vehicle_demand[i]; }},
    {"wheel_rail_force", "N", S::wheelset, "Wheel–rail force F_fb of the wheelset",
     [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].wheel_rail_force; }},
    {"angular_speed", "rad/s", S::wheelset, "Wheel rotational speed θ̇",
     [](const M&, const St& s, const O&, I j) { return s.wheelsets[j].angular_speed; }},
    {"wheel_load", "N", S::wheelset, "Normal load of the wheelset (both wheels), §2.3",
     [](const M&, const St&, const O& o, I j) { return o.wheel_load[j]; }},
    {"adhesion", "1", S::wheelset, "Incoming adhesion μ0 at the wheelset, sand included (§2.1 item 5)",
     [](const M&, const St&, const O& o, I j) { return o.adhesion_in[j]; }},
    {"adhesion_out", "1", S::wheelset, "Adhesion μ0 left behind for the wheelsets that follow (§2.1 item 4)",
     [](const M&, const St&, const O& o, I j) { return o.adhesion_out[j]; }},
    {"force_per_load", "1", S::wheelset, "Wheel–rail force / load, eq. (11)",
     [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].adhesion; }},
    {"friction_coefficient", "1", S::wheelset, "Friction coefficient μ(w) at the slip velocity, eq. (8)",
     [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].friction_coefficient; }},
    {"creepage", "1", S::wheelset, "Creepage (wheel slide) s",
     [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].creepage; }},
    {"wsp_slide", "1", S::wheelset, "Wheel slide measured by the WSP against its reference speed",
     [](const M&, const St&, const O& o, I j) { return o.wsp_slide[j]; }},
    {"wsp_status", "1", S::wheelset, "WSP channel releasing the brake (1) or applying (0)",
     [](const M& m, const St& s, const O&, I j) { return s.wsp[m.wheelsets[j].wsp_channel].releasing ? 1.0 : 0.0; }},
    {"sander_status", "1", S::wheelset, "Its sander laying sand (1) or not (0; also when none is fitted)",
     [](const M& m, const St& s, const O&, I j) {
       return m.wheelsets[j].sander >= 0 && s.sanders[static_cast<I>(m.wheelsets[j].sander)].laying ? 1.0 : 0.0;
     }},
    {"sand_boost", "1", S::wheelset, "Adhesion increment from its own sander this step",
     [](const M&, const St&, const O& o, I j) { return o.sand_boost[j]; }},
    {"dynamic_brake_enabled", "1", S::wheelset, "Dynamic brake fitted on it and not isolated (1)",
     [](const M& m, const St& s, const O&, I j) {
       const auto& w = m.wheelsets[j];
       return m.vehicles[static_cast<I>(w.vehicle)].dynamic_brake.enabled && w.dynamic_brake_share > 0.0 &&
                      !s.wsp[w.wsp_channel].dynamic_brake_isolated
                  ? 1.0
                  : 0.0;
     }},
    {"friction_brake_on", "1", S::wheelset, "Brake cylinder applying (torque above 1 N·m) (1)",
     [](const M&, const St& s, const O&, I j) { return s.wheelsets[j].friction_torque > 1.0 ? 1.0 : 0.0; }},
    {"contact_temperature", "K", S::wheelset, "Absolute contact patch temperature: rail temperature + the rise θ_w",
     [](const M& m, const St&, const O& o, I j) { return m.rail_temperature + o.wheelsets[j].temperature_rise; }},
    {"temperature_rise", "K", S::wheelset, "Flash temperature rise θ_w of the contact patch above the rail, eq. (14)",
     [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].temperature_rise; }},
    {"friction_brake_demand", "N", S::wheelset, "Friction brake force demand at the rail",
     [](const M&, const St&, const O& o, I j) { return o.friction_force_demand[j]; }},
    {"dynamic_brake_demand", "N", S::wheelset, "Dynamic brake force demand at the rail",
     [](const M&, const St&, const O& o, I j) { return o.dynamic_force_demand[j]; }},
    {"friction_brake_torque", "N*m", S::wheelset, "Torque transmitted by the friction brake",
     [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].friction_torque; }},
    {"dynamic_brake_torque", "N*m", S::wheelset, "Torque transmitted by the dynamic brake",
     [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].dynamic_torque; }},
    {"locked", "1", S::wheelset, "Wheelset held at standstill by its brake (1) or turning (0)",
     [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].locked ? 1.0 : 0.0; }},
};

}  // namespace

std::span<const Signal> signals() noexcept { return table; }

const Signal* find_signal(std::string_view name) noexcept {
  for (const Signal& s : table) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

}  // namespace labrador
