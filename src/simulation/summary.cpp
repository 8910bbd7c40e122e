#include "simulation/summary.hpp"

#include <algorithm>
#include <cstdio>
#include <string_view>

#include "core/choice_name.hpp"
#include "simulation/utilisation.hpp"

namespace labrador {

std::span<const Choice<EndReason>> end_reasons() noexcept {
  static constexpr Choice<EndReason> reasons[] = {
      {"standstill", EndReason::standstill, "The train stopped"},
      {"time_limit", EndReason::time_limit, "simulation.time_limit was reached first"},
      {"distance_limit", EndReason::distance_limit, "simulation.distance_limit was reached first"},
      {"non_finite", EndReason::non_finite, "A quantity became non-finite (see failure)"},
      {"cancelled", EndReason::cancelled, "The run was stopped before its end"},
  };
  return reasons;
}

namespace {

// Adds `name` to the comma-separated list `list` unless it is there.
void add_distinct(std::string& list, std::string_view name) {
  std::string_view rest = list;
  while (!rest.empty()) {
    const std::size_t comma = rest.find(", ");
    if (rest.substr(0, comma) == name) return;
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 2);
  }
  if (!list.empty()) list += ", ";
  list += name;
}

}  // namespace

ModelChoicesSummary model_choices(const Model& m) {
  ModelChoicesSummary c{m.model, m.conditioning.law, m.conditioning.recovery, {}, {}};
  for (const SanderModel& k : m.sanders) {
    add_distinct(c.sander_control, choice_name(sander_control_choices, k.params.control));
  }
  if (m.sanders.empty()) c.sander_control = "none";
  for (const VehicleModel& v : m.vehicles) {
    add_distinct(c.wsp_reference, choice_name(wsp_reference_choices, v.wsp.reference));
  }
  return c;
}

RunSummary summarise(const Model& m, const RunResult& r) {
  const State& f = r.final_state;
  RunSummary s;
  s.model_choices = model_choices(m);
  s.end = r.reason;
  if (!r.failure.empty()) s.failure = r.failure;
  s.stopped = r.reason == EndReason::standstill;
  s.initial_speed = m.initial_speed;
  s.final_speed = f.speed;
  s.stopping_distance = stopping_distance(m, r);
  s.stopping_time = f.time;
  // Mean deceleration by time (Δv/t) and by distance (v0²/2s, EN 14531-1's mean-value convention).
  s.mean_deceleration = f.time > 0 ? (m.initial_speed - f.speed) / f.time : 0.0;
  s.mean_deceleration_distance =
      s.stopping_distance > 0 ? (m.initial_speed * m.initial_speed - f.speed * f.speed) / (2.0 * s.stopping_distance)
                              : 0.0;
  if (r.recording) s.adhesion_utilisation = adhesion_utilisation(m, *r.recording);

  const EnergyLedger& e = r.statistics.energy;
  s.energy = {
      e.initial_kinetic, kinetic_energy(m, f), e.work.friction_brake, e.work.dynamic_brake,
      e.work.drag,       e.work.gradient,      e.work.slip,           energy_balance_residual(m, f, r.statistics)};

  s.rail_temperature = m.rail_temperature;
  for (std::size_t j = 0; j < r.statistics.wheelsets.size(); ++j) {
    const WheelsetStatistics& w = r.statistics.wheelsets[j];
    s.max_temperature_rise = std::max(s.max_temperature_rise, w.max_temperature_rise);
    s.wheelsets.push_back({j, static_cast<std::size_t>(m.wheelsets[j].vehicle), w.max_creepage, w.slide_time,
                           w.slide_distance, w.locked_time, w.longest_lock, m.rail_temperature + w.max_temperature_rise,
                           w.max_temperature_rise, w.slide_energy, w.austenitising_time});
  }
  s.max_contact_temperature = m.rail_temperature + s.max_temperature_rise;

  // §3.6: WSP cycles per channel; isolation only where there is a dynamic brake to isolate.
  for (std::size_t c = 0; c < f.wsp.size(); ++c) {
    ChannelSummary channel;
    channel.channel = c;
    channel.releases = f.wsp[c].releases;
    channel.reapplications = f.wsp[c].reapplications;
    for (std::size_t k = 0; k < m.wheelsets.size(); ++k) {
      if (m.wheelsets[k].wsp_channel == c) channel.wheelsets.push_back(k);
    }
    if (channel_has_dynamic_brake(m, c)) channel.dynamic_brake_isolated = f.wsp[c].dynamic_brake_isolated;
    if (m.vehicles[channel_vehicle(m, c)].wsp.valves.enabled) {
      const WspState& w = f.wsp[c];
      channel.longest_release = w.longest_release;
      channel.dump_time = w.dump_time;
      channel.safety_trips = w.safety_trips;
      channel.rotation_alarms = w.rotation_alarms;
    }
    s.wsp.cycles += channel.releases;
    s.wsp.channels.push_back(std::move(channel));
  }
  // docs/wsp.md §2: the air of the vehicles with valves as fitted.
  for (std::size_t v = 0; v < m.vehicles.size(); ++v) {
    if (!m.vehicles[v].wsp.valves.enabled) continue;
    const AirSupplyState& air = f.air[v];
    s.wsp.air_used = s.wsp.air_used.value_or(0.0) + air.air_used;
    s.wsp.air_dumped = s.wsp.air_dumped.value_or(0.0) + air.air_dumped;
    s.wsp.lowest_reservoir_pressure =
        std::min(s.wsp.lowest_reservoir_pressure.value_or(air.lowest_pressure), air.lowest_pressure);
  }
  // §3.7: sand used per sander, and per metre of each rail while it laid.
  for (std::size_t k = 0; k < f.sanders.size(); ++k) {
    const SanderState& sander = f.sanders[k];
    const double used = sander.sand_used;
    const double per_metre = sander.sanding_distance > 0.0 ? 0.5 * used / sander.sanding_distance : 0.0;
    s.sanding.sanders.push_back({m.sanders[k].wheelset, used, sander.sanding_time,
                                 m.sanders[k].params.hopper_capacity - used, per_metre, m.sanders[k].params.control});
    s.sanding.sand_used += used;
    s.sanding.sanding_time += sander.sanding_time;
  }
  // GM/RT2461: the sand laid under the rear two axles where they stand.
  for (std::size_t j = m.wheelsets.size() >= 2 ? m.wheelsets.size() - 2 : 0; j < m.wheelsets.size(); ++j) {
    const double laid = f.adhesion_map.read(f.position - m.wheelsets[j].offset).sand_laid;
    s.sanding.rear_axles_sand = std::max(s.sanding.rear_axles_sand, laid);
  }
  if (s.stopped && s.sanding.rear_axles_sand >= gm_rt2461_rear_axle_limit) {
    char text[128];
    std::snprintf(text, sizeof text,
                  "the rear two axles stopped on sand laid at %.1f g/m per rail, at or above GM/RT2461's 7.5 g/m",
                  1e3 * s.sanding.rear_axles_sand);
    s.sanding.warning = text;
    s.warnings.push_back({"sander", std::string("warning: ") + text});
  }
  s.slide_creepage_threshold = m.slide_creepage;
  s.time_step = m.time_step;
  return s;
}

}  // namespace labrador
