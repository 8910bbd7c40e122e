#include "simulation/signals.hpp"

#include <vector>

namespace labrador {
namespace {

using S = SignalScope;
using M = Model;
using St = State;
using O = StepOutputs;
using I = std::size_t;

// A plain field is named once, by a locator; value() and the recorder's
// direct read both go through it, so the two cannot disagree.
template <class T>
const St& owner(const St& s, const O&, T St::*) noexcept {
  return s;
}
template <class T>
const O& owner(const St&, const O& o, T O::*) noexcept {
  return o;
}
template <class T>
const std::vector<WheelsetState>& wheelset_rows(const St& s, const O&, T WheelsetState::*) noexcept {
  return s.wheelsets;
}
template <class T>
const std::vector<WheelsetOutputs>& wheelset_rows(const St&, const O& o, T WheelsetOutputs::*) noexcept {
  return o.wheelsets;
}
const std::byte* bytes(const double* p) noexcept { return reinterpret_cast<const std::byte*>(p); }

// A train signal: one double of State or StepOutputs.
template <auto field>
SignalField train_field(const St& s, const O& o) noexcept {
  return {bytes(&(owner(s, o, field).*field)), 0};
}
// A vehicle or wheelset signal kept as a vector of doubles, one per place.
template <auto field>
SignalField place_field(const St& s, const O& o) noexcept {
  return {bytes((owner(s, o, field).*field).data()), sizeof(double)};
}
// A wheelset signal kept in each WheelsetState or WheelsetOutputs.
template <auto field>
SignalField wheelset_field(const St& s, const O& o) noexcept {
  const auto& rows = wheelset_rows(s, o, field);
  return {bytes(&(rows.data()->*field)), sizeof(rows[0])};
}

template <SignalField (*locate)(const St&, const O&)>
double read(const M&, const St& s, const O& o, I i) {
  return *locate(s, o).at(i);
}
template <SignalField (*locate)(const St&, const O&)>
constexpr Signal plain(std::string_view name, std::string_view unit, S scope, std::string_view meaning) {
  return {name, unit, scope, meaning, read<locate>, locate};
}

// Signals computed from State and StepOutputs where they are read.
double wsp_status(const M& m, const St& s, const O&, I j) {
  return s.wsp[m.wheelsets[j].wsp_channel].releasing ? 1.0 : 0.0;
}
double wsp_valve(const M& m, const St& s, const O&, I j) {
  return static_cast<double>(s.wsp[m.wheelsets[j].wsp_channel].command);
}
double reservoir_pressure(const M&, const St& s, const O&, I v) { return s.air[v].reservoir_pressure; }
double sander_status(const M& m, const St& s, const O&, I j) {
  return m.wheelsets[j].sander >= 0 && s.sanders[static_cast<I>(m.wheelsets[j].sander)].laying ? 1.0 : 0.0;
}
double dynamic_brake_enabled(const M& m, const St& s, const O&, I j) {
  const auto& w = m.wheelsets[j];
  return m.vehicles[static_cast<I>(w.vehicle)].dynamic_brake.enabled && w.dynamic_brake_share > 0.0 &&
                 !s.wsp[w.wsp_channel].dynamic_brake_isolated
             ? 1.0
             : 0.0;
}
double friction_brake_on(const M&, const St& s, const O&, I j) {
  return s.wheelsets[j].friction_torque > 1.0 ? 1.0 : 0.0;
}
double contact_temperature(const M& m, const St&, const O& o, I j) {
  return m.rail_temperature + o.wheelsets[j].temperature_rise;
}
double locked(const M&, const St&, const O& o, I j) { return o.wheelsets[j].locked ? 1.0 : 0.0; }

template <double (*value)(const M&, const St&, const O&, I)>
void values(const M& m, const St& s, const O& o, std::span<const ComputedRead> reads, double* row) {
  for (const ComputedRead& r : reads) row[r.column] = value(m, s, o, r.index);
}
template <double (*value)(const M&, const St&, const O&, I)>
constexpr Signal computed(std::string_view name, std::string_view unit, S scope, std::string_view meaning) {
  return {name, unit, scope, meaning, value, nullptr, values<value>};
}

// Per-step computation stays in step(); these only read what it produced.
constexpr Signal table[] = {
    plain<train_field<&St::position>>("position", "m", S::train, "Position x of the leading wheelset"),
    plain<train_field<&St::speed>>("speed", "m/s", S::train, "Train speed ẋ"),
    plain<train_field<&O::acceleration>>("acceleration", "m/s^2", S::train, "Train acceleration ẍ, eq. (5)"),
    plain<train_field<&O::brake_demand>>("brake_demand", "m/s^2", S::train, "Driver's brake demand (§3.5)"),
    plain<train_field<&O::drag>>("drag", "N", S::train, "Davis drag F_w, eq. (12)"),
    plain<train_field<&O::gradient_force>>("gradient_force", "N", S::train, "Gradient force Σ F_grad, eq. (13)"),
    plain<place_field<&O::vehicle_gradient>>("gradient", "1", S::vehicle, "Gradient i at the vehicle centre, eq. (4)"),
    plain<place_field<&St::reference_speed>>("reference_speed", "m/s", S::vehicle,
                                             "Train speed as the vehicle's WSP knows it (true or estimated)"),
    plain<place_field<&O::vehicle_demand>>("brake_force_demand", "N", S::vehicle,
                                           "Brake force asked of the vehicle by the train (§2.2 item 3)"),
    computed<reservoir_pressure>("reservoir_pressure", "Pa", S::vehicle,
                                 "Gauge pressure of its brake supply reservoir (wsp.valves; else its charged value)"),
    plain<wheelset_field<&WheelsetOutputs::wheel_rail_force>>("wheel_rail_force", "N", S::wheelset,
                                                              "Wheel–rail force F_fb of the wheelset"),
    plain<wheelset_field<&WheelsetState::angular_speed>>("angular_speed", "rad/s", S::wheelset,
                                                         "Wheel rotational speed θ̇"),
    plain<place_field<&O::wheel_load>>("wheel_load", "N", S::wheelset,
                                       "Normal load of the wheelset (both wheels), §2.3"),
    plain<place_field<&O::adhesion_in>>("adhesion", "1", S::wheelset,
                                        "Incoming adhesion μ0 at the wheelset, sand included (§2.1 item 5)"),
    plain<place_field<&O::adhesion_out>>("adhesion_out", "1", S::wheelset,
                                         "Adhesion μ0 left behind for the wheelsets that follow (§2.1 item 4)"),
    plain<wheelset_field<&WheelsetOutputs::adhesion>>("force_per_load", "1", S::wheelset,
                                                      "Wheel–rail force / load, eq. (11)"),
    plain<wheelset_field<&WheelsetOutputs::friction_coefficient>>(
        "friction_coefficient", "1", S::wheelset, "Friction coefficient μ(w) at the slip velocity, eq. (8)"),
    plain<wheelset_field<&WheelsetOutputs::creepage>>("creepage", "1", S::wheelset, "Creepage (wheel slide) s"),
    plain<place_field<&O::wsp_slide>>("wsp_slide", "1", S::wheelset,
                                      "Wheel slide measured by the WSP against its reference speed"),
    computed<wsp_status>("wsp_status", "1", S::wheelset, "WSP channel releasing the brake (1) or applying (0)"),
    computed<wsp_valve>("wsp_valve", "1", S::wheelset,
                        "Its WSP channel's valve command: 0 apply, 1 hold, 2 dump (docs/wsp.md §2)"),
    plain<place_field<&O::cylinder_pressure>>("cylinder_pressure", "Pa", S::wheelset,
                                              "Brake-cylinder gauge pressure (wsp.valves; else 0)"),
    computed<sander_status>("sander_status", "1", S::wheelset,
                            "Its sander laying sand (1) or not (0; also when none is fitted)"),
    plain<place_field<&O::sand_boost>>("sand_boost", "1", S::wheelset,
                                       "Adhesion increment from its own sander this step"),
    computed<dynamic_brake_enabled>("dynamic_brake_enabled", "1", S::wheelset,
                                    "Dynamic brake fitted on it and not isolated (1)"),
    computed<friction_brake_on>("friction_brake_on", "1", S::wheelset,
                                "Brake cylinder applying (torque above 1 N·m) (1)"),
    computed<contact_temperature>("contact_temperature", "K", S::wheelset,
                                  "Absolute contact patch temperature: rail temperature + the rise θ_w"),
    plain<wheelset_field<&WheelsetOutputs::temperature_rise>>(
        "temperature_rise", "K", S::wheelset,
        "Flash temperature rise θ_w of the contact patch above the rail, eq. (14)"),
    plain<place_field<&O::friction_force_demand>>("friction_brake_demand", "N", S::wheelset,
                                                  "Friction brake force demand at the rail"),
    plain<place_field<&O::dynamic_force_demand>>("dynamic_brake_demand", "N", S::wheelset,
                                                 "Dynamic brake force demand at the rail"),
    plain<wheelset_field<&WheelsetOutputs::friction_torque>>("friction_brake_torque", "N*m", S::wheelset,
                                                             "Torque transmitted by the friction brake"),
    plain<wheelset_field<&WheelsetOutputs::dynamic_torque>>("dynamic_brake_torque", "N*m", S::wheelset,
                                                            "Torque transmitted by the dynamic brake"),
    computed<locked>("locked", "1", S::wheelset, "Wheelset held at standstill by its brake (1) or turning (0)"),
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
