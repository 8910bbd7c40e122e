#include "simulation/summary.hpp"

#include <algorithm>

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

RunSummary summarise(const Model& m, const RunResult& r) {
  const State& f = r.final_state;
  RunSummary s;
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
                           w.max_temperature_rise});
  }
  s.max_contact_temperature = m.rail_temperature + s.max_temperature_rise;

  // §3.6: WSP cycles per channel; isolation only where there is a dynamic brake to isolate.
  for (std::size_t c = 0; c < f.wsp.size(); ++c) {
    ChannelSummary channel{c, {}, f.wsp[c].releases, f.wsp[c].reapplications, std::nullopt};
    for (std::size_t k = 0; k < m.wheelsets.size(); ++k) {
      if (m.wheelsets[k].wsp_channel == c) channel.wheelsets.push_back(k);
    }
    if (channel_has_dynamic_brake(m, c)) channel.dynamic_brake_isolated = f.wsp[c].dynamic_brake_isolated;
    s.wsp.cycles += channel.releases;
    s.wsp.channels.push_back(std::move(channel));
  }
  // §3.7: sand used per sander.
  for (std::size_t k = 0; k < f.sanders.size(); ++k) {
    const double used = f.sanders[k].sand_used;
    s.sanding.sanders.push_back(
        {m.sanders[k].wheelset, used, f.sanders[k].sanding_time, m.sanders[k].params.hopper_capacity - used});
    s.sanding.sand_used += used;
  }
  s.slide_creepage_threshold = m.slide_creepage;
  s.time_step = m.time_step;
  return s;
}

}  // namespace labrador
