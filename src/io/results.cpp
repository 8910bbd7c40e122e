#include "io/results.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace labrador::io {
namespace fs = std::filesystem;

nlohmann::json run_summary(const LoadedScenario& s, const RunResult& r) {
  const Model& m = s.model;
  const State& f = r.final_state;
  const double distance = stopping_distance(m, r);
  const double time = f.time;
  const EnergyLedger& e = r.statistics.energy;
  const double final_kinetic = kinetic_energy(m, f);

  nlohmann::json j;
  j["scenario"] = s.scenario.name;
  j["source"] = s.source;
  j["end"] = end_reason_name(r.reason);
  if (!r.failure.empty()) j["failure"] = r.failure;
  j["initial_speed_m_s"] = m.initial_speed;
  j["stopped"] = r.reason == EndReason::standstill;
  j["stopping_distance_m"] = distance;
  j["stopping_time_s"] = time;
  j["final_speed_m_s"] = f.speed;
  // Mean deceleration by time (Δv/t) and by distance (v0²/2s, EN 14531-1's mean-value convention).
  j["mean_deceleration_m_s2"] = time > 0 ? (m.initial_speed - f.speed) / time : 0.0;
  j["mean_deceleration_distance_m_s2"] =
      distance > 0 ? (m.initial_speed * m.initial_speed - f.speed * f.speed) / (2.0 * distance) : 0.0;
  j["energy_J"] = {{"initial_kinetic", e.initial_kinetic},
                   {"final_kinetic", final_kinetic},
                   {"friction_brake", e.work.friction_brake},
                   {"dynamic_brake", e.work.dynamic_brake},
                   {"drag", e.work.drag},
                   {"gradient", e.work.gradient},
                   {"wheel_rail_slip", e.work.slip},
                   {"balance_residual", energy_balance_residual(m, f, r.statistics)}};
  nlohmann::json ws = nlohmann::json::array();
  double max_rise = 0.0;
  for (std::size_t j2 = 0; j2 < r.statistics.wheelsets.size(); ++j2) {
    const WheelsetStatistics& w = r.statistics.wheelsets[j2];
    max_rise = std::max(max_rise, w.max_temperature_rise);
    ws.push_back({{"wheelset", j2 + 1},
                  {"vehicle", m.wheelsets[j2].vehicle + 1},
                  {"max_creepage", w.max_creepage},
                  {"slide_time_s", w.slide_time},
                  {"slide_distance_m", w.slide_distance},
                  {"locked_time_s", w.locked_time},
                  {"longest_lock_s", w.longest_lock},
                  {"max_contact_temperature_K", m.rail_temperature + w.max_temperature_rise},
                  {"max_temperature_rise_K", w.max_temperature_rise}});
  }
  // The rail temperature is constant, so the hottest contact is the largest rise above it.
  j["rail_temperature_K"] = m.rail_temperature;
  j["max_contact_temperature_K"] = m.rail_temperature + max_rise;
  j["max_temperature_rise_K"] = max_rise;

  // §3.6: WSP cycles per channel; §3.7: sand used per sander.
  nlohmann::json channels = nlohmann::json::array();
  int releases = 0;
  for (std::size_t c = 0; c < f.wsp.size(); ++c) {
    nlohmann::json wheelsets = nlohmann::json::array();
    for (std::size_t k = 0; k < m.wheelsets.size(); ++k) {
      if (m.wheelsets[k].wsp_channel == c) wheelsets.push_back(k + 1);
    }
    channels.push_back({{"channel", c + 1},
                        {"wheelsets", wheelsets},
                        {"releases", f.wsp[c].releases},
                        {"reapplications", f.wsp[c].reapplications},
                        {"dynamic_brake_isolated", f.wsp[c].dynamic_brake_isolated}});
    releases += f.wsp[c].releases;
  }
  j["wsp"] = {{"cycles", releases}, {"channels", channels}};
  nlohmann::json sanders = nlohmann::json::array();
  double sand = 0.0;
  for (std::size_t k = 0; k < f.sanders.size(); ++k) {
    sanders.push_back({{"wheelset", m.sanders[k].wheelset + 1},
                       {"sand_used_kg", f.sanders[k].sand_used},
                       {"sanding_time_s", f.sanders[k].sanding_time},
                       {"sand_left_kg", m.sanders[k].params.hopper_capacity - f.sanders[k].sand_used}});
    sand += f.sanders[k].sand_used;
  }
  j["sanding"] = {{"sand_used_kg", sand}, {"sanders", sanders}};
  j["slide_creepage_threshold"] = m.slide_creepage;
  j["wheelsets"] = ws;
  j["time_step_s"] = m.time_step;
  return j;
}

void write_timeseries_csv(const Recorder& rec, std::ostream& out) {
  out << "time [s]";
  for (const Column& c : rec.columns()) out << ',' << c.name << " [" << c.signal->unit << ']';
  out << '\n';
  for (std::size_t row = 0; row < rec.rows(); ++row) {
    out << fmt::format("{}", rec.time(row));
    for (std::size_t c = 0; c < rec.columns().size(); ++c) out << ',' << fmt::format("{}", rec.value(row, c));
    out << '\n';
  }
}

void write_results(const fs::path& dir, bool force, const LoadedScenario& s, const RunResult& r) {
  std::vector<OutputFile> files;
  if (r.recording) files.push_back({"timeseries.csv", [&](std::ostream& o) { write_timeseries_csv(*r.recording, o); }});
  files.push_back({"summary.json", [&](std::ostream& o) { o << run_summary(s, r).dump(2) << '\n'; }});
  files.push_back({"scenario.resolved.toml", [&](std::ostream& o) { o << resolved_scenario_toml(s.scenario, s.source); }});
  write_directory(dir, force, files);
}

std::string summary_text(const LoadedScenario& s, const RunResult& r) {
  const nlohmann::json j = run_summary(s, r);
  const Model& m = s.model;
  std::string out;
  out += fmt::format("{}\n", s.scenario.name);
  out += fmt::format("  train: {} vehicle(s), {} wheelsets, {:.1f} t; from {:.1f} mph ({:.2f} m/s)\n", m.vehicles.size(),
                     m.wheelsets.size(), m.mass / 1000.0, m.initial_speed / 0.44704, m.initial_speed);
  out += fmt::format("  end: {}\n", j["end"].get<std::string>());
  if (!r.failure.empty()) out += fmt::format("  failure: {}\n", r.failure);
  out += fmt::format("  stopping distance  {:10.2f} m\n", j["stopping_distance_m"].get<double>());
  out += fmt::format("  stopping time      {:10.2f} s\n", j["stopping_time_s"].get<double>());
  out += fmt::format("  mean deceleration  {:10.3f} m/s² ({:.2f} %g) by time; {:.3f} m/s² by distance\n",
                     j["mean_deceleration_m_s2"].get<double>(), 100.0 * j["mean_deceleration_m_s2"].get<double>() / 9.80665,
                     j["mean_deceleration_distance_m_s2"].get<double>());
  const auto& e = j["energy_J"];
  out += fmt::format("  energy [MJ]: initial {:.3f}; friction brake {:.3f}, dynamic brake {:.3f}, drag {:.3f}, "
                     "gradient {:.3f}, slip {:.4f}; residual {:.2e}\n",
                     e["initial_kinetic"].get<double>() / 1e6, e["friction_brake"].get<double>() / 1e6,
                     e["dynamic_brake"].get<double>() / 1e6, e["drag"].get<double>() / 1e6,
                     e["gradient"].get<double>() / 1e6, e["wheel_rail_slip"].get<double>() / 1e6,
                     e["balance_residual"].get<double>() / 1e6);
  out += fmt::format("  WSP cycles {}; sand used {:.2f} kg\n", j["wsp"]["cycles"].get<int>(),
                     j["sanding"]["sand_used_kg"].get<double>());
  out += fmt::format("  contact temperature: rail {:.2f} K, at most {:.1f} K (a rise of {:.1f} K)\n",
                     m.rail_temperature, j["max_contact_temperature_K"].get<double>(),
                     j["max_temperature_rise_K"].get<double>());
  out += "  wheelset  max creepage  slide time [s]  locked [s]  max contact temp [K]  max rise [K]\n";
  for (const auto& w : j["wheelsets"]) {
    out += fmt::format("  {:>8}  {:12.4f}  {:14.2f}  {:10.2f}  {:20.1f}  {:12.1f}\n", w["wheelset"].get<int>(),
                       w["max_creepage"].get<double>(), w["slide_time_s"].get<double>(), w["locked_time_s"].get<double>(),
                       w["max_contact_temperature_K"].get<double>(), w["max_temperature_rise_K"].get<double>());
  }
  return out;
}

}  // namespace labrador::io
