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
    {"position", "m", S::train, "Position x of the leading wheelset", [](const M&, const St& s, const O&, I) { return s.position; }},
    {"speed", "m/s", S::train, "Train speed ẋ", [](const M&, const St& s, const O&, I) { return s.speed; }},
    {"acceleration", "m/s²", S::train, "Train acceleration ẍ, eq. (5)", [](const M&, const St&, const O& o, I) { return o.acceleration; }},
    {"brake_demand", "m/s²", S::train, "Driver's brake demand (§3.5)", [](const M&, const St&, const O& o, I) { return o.brake_demand; }},
    {"drag", "N", S::train, "Davis drag F_w, eq. (12)", [](const M&, const St&, const O& o, I) { return o.drag; }},
    {"gradient_force", "N", S::train, "Gradient force Σ F_grad, eq. (13)", [](const M&, const St&, const O& o, I) { return o.gradient_force; }},
    {"gradient", "1", S::vehicle, "Gradient i at the vehicle centre, eq. (4)", [](const M&, const St&, const O& o, I i) { return o.vehicle_gradient[i]; }},
    {"wheel_rail_force", "N", S::wheelset, "Wheel–rail force F_fb of the wheelset", [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].wheel_rail_force; }},
    {"angular_speed", "rad/s", S::wheelset, "Wheel rotational speed θ̇", [](const M&, const St& s, const O&, I j) { return s.wheelsets[j].angular_speed; }},
    {"wheel_load", "N", S::wheelset, "Normal load of the wheelset (both wheels)", [](const M& m, const St&, const O&, I j) { return 2.0 * m.wheelsets[j].wheel_load; }},
    {"adhesion", "1", S::wheelset, "Incoming adhesion μ0 at the wheelset", [](const M&, const St&, const O& o, I j) { return o.adhesion_in[j]; }},
    {"force_per_load", "1", S::wheelset, "Wheel–rail force / load, eq. (11)", [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].adhesion; }},
    {"creepage", "1", S::wheelset, "Creepage (wheel slide) s", [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].creepage; }},
    {"wsp_status", "1", S::wheelset, "WSP releasing (1) or not (0); not fitted in this version", [](const M&, const St&, const O&, I) { return 0.0; }},
    {"sander_status", "1", S::wheelset, "Sanding (1) or not (0); not fitted in this version", [](const M&, const St&, const O&, I) { return 0.0; }},
    {"temperature", "K", S::wheelset, "Contact patch temperature θ_w, eq. (14)", [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].temperature; }},
    {"friction_brake_demand", "N", S::wheelset, "Friction brake force demand at the rail", [](const M&, const St&, const O& o, I j) { return o.friction_force_demand[j]; }},
    {"dynamic_brake_demand", "N", S::wheelset, "Dynamic brake force demand at the rail", [](const M&, const St&, const O& o, I j) { return o.dynamic_force_demand[j]; }},
    {"friction_brake_torque", "N·m", S::wheelset, "Torque transmitted by the friction brake", [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].friction_torque; }},
    {"dynamic_brake_torque", "N·m", S::wheelset, "Torque transmitted by the dynamic brake", [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].dynamic_torque; }},
    {"locked", "1", S::wheelset, "Wheelset held at standstill by its brake (1) or turning (0)", [](const M&, const St&, const O& o, I j) { return o.wheelsets[j].locked ? 1.0 : 0.0; }},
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
