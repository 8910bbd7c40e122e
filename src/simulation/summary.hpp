// simulation/summary.hpp — the one typed result of a run.
//
// RunSummary holds what a run amounts to: how it ended, stopping distance and
// time, decelerations, energy by sink, adhesion utilisation, and per
// wheelset, WSP channel and sander what they did. summarise() builds it from
// a run; every front end reads it (summary.json and the terminal summary in
// io/, the validation suite in studies/), so a figure is computed once.
//
// Its visit() names each field once — key, unit and meaning — in the manner
// of the parameter list (core/fields.hpp). A visitor provides:
//   number(const double&, const OutputField&)
//   count(const int&, const OutputField&)
//   index(const std::size_t&, const OutputField&)     0-based here, 1-based for people
//   index_list(const std::vector<std::size_t>&, const OutputField&)
//   flag(const bool&, const OutputField&)
//   choice(const E&, const OutputField&, std::span<const Choice<E>>)
//   text(const std::string&, const OutputField&)
//   optional_number, optional_flag, optional_text     written only when they hold a value
//   table(const T&, const OutputField&)               a nested struct with its own visit()
//   table_list(const std::vector<T>&, const OutputField&)
// Keys keep the unit suffix summary.json has always had ("stopping_distance_m").
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/fields.hpp"
#include "simulation/model.hpp"
#include "simulation/run.hpp"

namespace labrador {

struct OutputField {
  std::string_view key;
  std::string_view unit;  // SI, in ASCII ("m/s^2"); "1" for a ratio, "" for counts, names and flags
  std::string_view meaning;
};

// The end reasons, named as summary.json writes them.
std::span<const Choice<EndReason>> end_reasons() noexcept;

struct EnergySummary {
  double initial_kinetic = 0.0;  // ½Mẋ0² + ½ΣJθ̇0² [J]
  double final_kinetic = 0.0;
  double friction_brake = 0.0;  // work done on each sink [J]
  double dynamic_brake = 0.0;
  double drag = 0.0;
  double gradient = 0.0;
  double wheel_rail_slip = 0.0;
  double balance_residual = 0.0;  // initial − final − Σ work [J]: 0 for an exact integration

  // The residual as a fraction of the initial kinetic energy.
  [[nodiscard]] double relative_residual() const noexcept { return balance_residual / initial_kinetic; }
};

template <class V>
void visit(V& v, const EnergySummary& e) {
  v.number(e.initial_kinetic, {"initial_kinetic", "J", "Kinetic energy at the start, rotating masses included"});
  v.number(e.final_kinetic, {"final_kinetic", "J", "Kinetic energy at the end"});
  v.number(e.friction_brake, {"friction_brake", "J", "Dissipated by the friction brakes, Σ∫T_f·θ̇ dt"});
  v.number(e.dynamic_brake, {"dynamic_brake", "J", "Taken by the dynamic brakes, Σ∫T_d·θ̇ dt"});
  v.number(e.drag, {"drag", "J", "Dissipated by Davis drag, ∫F_w·ẋ dt (eq. 12)"});
  v.number(e.gradient, {"gradient", "J", "Into height, ∫ΣF_grad·ẋ dt (eq. 13; negative on a falling gradient)"});
  v.number(e.wheel_rail_slip, {"wheel_rail_slip", "J", "Dissipated in the contacts by slip, Σ∫F·(ẋ − θ̇R) dt"});
  v.number(e.balance_residual, {"balance_residual", "J", "Initial − final kinetic energy − Σ work: integration error"});
}

struct WheelsetSummary {
  std::size_t wheelset = 0;  // along the train (paper Fig. 7)
  std::size_t vehicle = 0;
  double max_creepage = 0.0;
  double slide_time = 0.0;
  double slide_distance = 0.0;
  double locked_time = 0.0;
  double longest_lock = 0.0;
  double max_contact_temperature = 0.0;  // rail temperature + the largest rise
  double max_temperature_rise = 0.0;
  double slide_energy = 0.0;        // [J]
  double austenitising_time = 0.0;  // [s]
};

template <class V>
void visit(V& v, const WheelsetSummary& w) {
  v.index(w.wheelset, {"wheelset", "", "Wheelset number along the train (1 = leading)"});
  v.index(w.vehicle, {"vehicle", "", "Vehicle it belongs to (1 = leading)"});
  v.number(w.max_creepage, {"max_creepage", "1", "Largest |creepage| over the run"});
  v.number(w.slide_time, {"slide_time_s", "s", "Time with |creepage| above slide_creepage_threshold"});
  v.number(w.slide_distance, {"slide_distance_m", "m", "Train distance run while it slid"});
  v.number(w.locked_time, {"locked_time_s", "s", "Time held at θ̇ = 0 by its brake"});
  v.number(w.longest_lock, {"longest_lock_s", "s", "Longest continuous time held at θ̇ = 0"});
  v.number(w.max_contact_temperature,
           {"max_contact_temperature_K", "K", "Largest absolute contact temperature: rail temperature + the rise"});
  v.number(w.max_temperature_rise, {"max_temperature_rise_K", "K", "Largest flash temperature rise θ_w, eq. (14)"});
  v.number(w.slide_energy, {"slide_energy_J", "J", "Energy dissipated in its contacts while it slid"});
  v.number(w.austenitising_time,
           {"austenitising_time_s", "s",
            "Time its contact was above wheelset.contact.thermal.austenitising_temperature (wheel-flat risk)"});
}

struct ChannelSummary {
  std::size_t channel = 0;
  std::vector<std::size_t> wheelsets;
  int releases = 0;
  int reapplications = 0;
  std::optional<bool> dynamic_brake_isolated;  // only where the channel acts on a dynamic brake
  // With wsp.valves (docs/wsp.md §2) only:
  std::optional<double> longest_release;  // longest continuous hold or dump [s]
  std::optional<double> dump_time;        // [s]
  std::optional<double> safety_trips;     // safety-timer trips (0 or 1: latched until the stop)
  std::optional<double> rotation_alarms;  // wheel rotation monitoring alarms
};

template <class V>
void visit(V& v, const ChannelSummary& c) {
  v.index(c.channel, {"channel", "", "WSP channel number along the train"});
  v.index_list(c.wheelsets, {"wheelsets", "", "Wheelsets it acts on"});
  v.count(c.releases, {"releases", "", "Brake releases (WSP cycles), paper §3.6"});
  v.count(c.reapplications, {"reapplications", "", "Brake re-applications"});
  v.optional_flag(c.dynamic_brake_isolated, {"dynamic_brake_isolated", "",
                                             "It isolated the dynamic brake for the rest of the stop (§2.6); "
                                             "only for a channel on a vehicle with a dynamic brake"});
  v.optional_number(c.longest_release,
                    {"longest_release_s", "s", "Longest continuous hold or dump of its valves (wsp.valves)"});
  v.optional_number(c.dump_time, {"dump_time_s", "s", "Time its dump valve was open (wsp.valves)"});
  v.optional_number(c.safety_trips,
                    {"safety_trips", "", "Safety-timer trips, EN 15595 §5.1.4 (wsp.valves; latched until the stop)"});
  v.optional_number(c.rotation_alarms,
                    {"rotation_alarms", "", "Wheel rotation monitoring alarms, EN 15595 §5.1.7 (wsp.valves)"});
}

struct WspSummary {
  int cycles = 0;  // releases over all channels
  std::vector<ChannelSummary> channels;
  // With wsp.valves on some vehicle (docs/wsp.md §2) only, over those vehicles:
  std::optional<double> air_used;                   // drawn by the cylinders, free air [m³]
  std::optional<double> air_dumped;                 // vented by WSP dumps, free air [m³]
  std::optional<double> lowest_reservoir_pressure;  // gauge [Pa]
};

template <class V>
void visit(V& v, const WspSummary& w) {
  v.count(w.cycles, {"cycles", "", "Brake releases over all channels"});
  v.optional_number(w.air_used, {"air_used_m3", "m^3", "Air drawn by the brake cylinders, as free air (wsp.valves)"});
  v.optional_number(w.air_dumped, {"air_dumped_m3", "m^3", "Air vented by WSP dumps, as free air (wsp.valves)"});
  v.optional_number(w.lowest_reservoir_pressure,
                    {"lowest_reservoir_pressure_Pa", "Pa", "Lowest gauge pressure of a supply reservoir (wsp.valves)"});
  v.table_list(w.channels, {"channels", "", "Per WSP channel"});
}

struct SanderSummary {
  std::size_t wheelset = 0;  // the wheelset it sands
  double sand_used = 0.0;
  double sanding_time = 0.0;
  double sand_left = 0.0;
  double sand_per_metre = 0.0;  // mean sand laid per metre of each rail while laying [kg/m]
  SanderControl control = SanderControl::wsp;
};

template <class V>
void visit(V& v, const SanderSummary& s) {
  v.index(s.wheelset, {"wheelset", "", "Wheelset it sands"});
  v.number(s.sand_used, {"sand_used_kg", "kg", "Sand laid, paper §3.7"});
  v.number(s.sanding_time, {"sanding_time_s", "s", "Time spent laying sand"});
  v.number(s.sand_left, {"sand_left_kg", "kg", "Sand left in its hopper"});
  v.number(s.sand_per_metre,
           {"sand_per_metre_per_rail_kg_m", "kg/m", "Mean sand laid per metre of each rail while it laid sand"});
  v.choice(s.control, {"control", "", "When it lays sand (sander.control, resolved)"},
           std::span<const Choice<SanderControl>>(sander_control_choices));
}

// GM/RT2461: the rear two axles of a multiple unit must not come to rest on
// sand laid at 7.5 g/m per rail or more (docs/sources.md §5.2).
inline constexpr double gm_rt2461_rear_axle_limit = 7.5e-3;  // [kg/m per rail]

struct SandingSummary {
  double sand_used = 0.0;              // over all sanders [kg]
  double sanding_time = 0.0;           // over all sanders [s]
  double rear_axles_sand = 0.0;        // most sand laid per rail under the rear two axles at the end [kg/m]
  std::optional<std::string> warning;  // the rear axles stopped on more sand than GM/RT2461 allows
  std::vector<SanderSummary> sanders;
};

template <class V>
void visit(V& v, const SandingSummary& s) {
  v.number(s.sand_used, {"sand_used_kg", "kg", "Sand laid by all sanders"});
  v.number(s.sanding_time, {"sanding_time_s", "s", "Time spent laying sand, summed over the sanders"});
  v.number(s.rear_axles_sand, {"rear_axles_sand_per_rail_kg_m", "kg/m",
                               "Sand laid per metre of each rail under the rear two axles at the end of the run"});
  v.optional_text(s.warning, {"warning", "",
                              "Set when the rear two axles stop on sand laid at GM/RT2461's 7.5 g/m "
                              "per rail or more"});
  v.table_list(s.sanders, {"sanders", "", "Per sander"});
}

// A value of the scenario that is possible but unusual (io/scenario_warnings.hpp).
struct WarningSummary {
  std::string key;      // dotted key path
  std::string message;  // as printed: "file:line:col: warning: 'key' = value: …"
};

template <class V>
void visit(V& v, const WarningSummary& w) {
  v.text(w.key, {"key", "", "The key it is about"});
  v.text(w.message, {"message", "", "The warning as run and check print it (file:line:column: warning: …)"});
}

// The model choices in force in the run (docs/model.md §Model choices): what
// an answer about sanders hangs on.
struct ModelChoicesSummary {
  ModelSet model = ModelSet::evidence;
  ConditioningLaw sand_law = ConditioningLaw::sand_only;
  RecoveryLaw recovery = RecoveryLaw::none;
  std::string sander_control;  // the sanders' controls, distinct, comma-separated ("none" without sanders)
  std::string wsp_reference;   // the vehicles' WSP reference speeds, distinct, comma-separated
};

template <class V>
void visit(V& v, const ModelChoicesSummary& c) {
  v.choice(c.model, {"model", "", "The scenario's `model`: the set its `model` defaults took"},
           std::span<const Choice<ModelSet>>(model_set_choices));
  v.choice(c.sand_law, {"sand_law", "", "environment.conditioning.law in force"},
           std::span<const Choice<ConditioningLaw>>(conditioning_law_choices));
  v.choice(c.recovery, {"recovery", "", "environment.conditioning.recovery in force (rail-head conditioning)"},
           std::span<const Choice<RecoveryLaw>>(recovery_law_choices));
  v.text(c.sander_control, {"sander_control", "", "sander.control in force"});
  v.text(c.wsp_reference, {"wsp_reference", "", "wsp.reference: the WSP's reference train speed"});
}

// The same for a model, as summarise() reports them.
[[nodiscard]] ModelChoicesSummary model_choices(const Model& m);

struct RunSummary {
  ModelChoicesSummary model_choices;
  EndReason end = EndReason::standstill;
  std::optional<std::string> failure;  // for a non-finite run: time, wheelset and quantity
  bool stopped = false;
  double initial_speed = 0.0;
  double final_speed = 0.0;
  double stopping_distance = 0.0;
  double stopping_time = 0.0;
  double mean_deceleration = 0.0;              // Δv/t
  double mean_deceleration_distance = 0.0;     // (v0² − v²)/2s
  std::optional<double> adhesion_utilisation;  // simulation/utilisation.hpp; needs the recorded signals
  double rail_temperature = 0.0;
  double max_contact_temperature = 0.0;  // the rail temperature is constant: rail + the largest rise
  double max_temperature_rise = 0.0;
  EnergySummary energy;
  WspSummary wsp;
  SandingSummary sanding;
  std::vector<WheelsetSummary> wheelsets;
  double slide_creepage_threshold = 0.0;
  double time_step = 0.0;
  // The run's own (the GM/RT2461 rear-axle one, from summarise()) after
  // those found when the scenario was read, which the front end that read it
  // puts before them.
  std::vector<WarningSummary> warnings;
};

template <class V>
void visit(V& v, const RunSummary& s) {
  v.table(s.model_choices, {"model_choices", "", "The model choices in force (docs/model.md §Model choices)"});
  v.choice(s.end, {"end", "", "How the run ended"}, end_reasons());
  v.optional_text(s.failure, {"failure", "", "Why a run failed: time, wheelset and quantity"});
  v.flag(s.stopped, {"stopped", "", "The train came to a standstill"});
  v.number(s.initial_speed, {"initial_speed_m_s", "m/s", "Train speed at the start"});
  v.number(s.final_speed, {"final_speed_m_s", "m/s", "Train speed at the end"});
  v.number(s.stopping_distance, {"stopping_distance_m", "m", "Distance run by the leading wheelset"});
  v.number(s.stopping_time, {"stopping_time_s", "s", "Duration of the run"});
  v.number(s.mean_deceleration, {"mean_deceleration_m_s2", "m/s^2", "Mean deceleration by time, Δv/t"});
  v.number(s.mean_deceleration_distance,
           {"mean_deceleration_distance_m_s2", "m/s^2", "Mean deceleration by distance, (v0² − v²)/2s (EN 14531-1)"});
  v.optional_number(s.adhesion_utilisation,
                    {"adhesion_utilisation", "1",
                     "Σ wheel–rail force / Σ peak of the Polach curve at each sample above 2 m/s (UIC 541-05 "
                     "strict form, docs/model.md); absent when the time series lacks the signals it needs"});
  v.number(s.rail_temperature, {"rail_temperature_K", "K", "Rail (ambient) temperature, environment.rail_temperature"});
  v.number(s.max_contact_temperature,
           {"max_contact_temperature_K", "K", "Largest absolute contact temperature of any wheelset"});
  v.number(s.max_temperature_rise, {"max_temperature_rise_K", "K", "Largest flash temperature rise of any wheelset"});
  v.table(s.energy, {"energy_J", "J", "Energy by sink, trapezoidal integral of each power"});
  v.table(s.wsp, {"wsp", "", "Wheel slide protection, paper §3.6"});
  v.table(s.sanding, {"sanding", "", "Sanders, paper §3.7"});
  v.table_list(s.wheelsets, {"wheelsets", "", "Per wheelset"});
  v.number(s.slide_creepage_threshold,
           {"slide_creepage_threshold", "1", "Creepage above which a wheelset counts as sliding"});
  v.number(s.time_step, {"time_step_s", "s", "Integration time step"});
  v.table_list(s.warnings, {"warnings", "",
                            "Unusual values of the scenario, used as given (docs/bounds.md, Warnings), then the run's "
                            "own (the GM/RT2461 rear-axle warning)"});
}

// What the run `r` of `m` amounts to.
[[nodiscard]] RunSummary summarise(const Model& m, const RunResult& r);

}  // namespace labrador
