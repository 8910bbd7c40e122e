// wheelset/wsp_valves.hpp — WSP valves and air as fitted (docs/wsp.md §2).
//
// The paper (§2.7, §3.6) lumps the pneumatics into a dead time and lags
// (friction_brake.hpp); WSP release sets the cylinder target to 0. When
// `wsp.valves.enabled`, each wheelset instead has a brake cylinder whose
// gauge pressure p moves, every step, as its channel's valve pair commands:
//   - apply: towards the relay valve's target p_t (from the delayed demand)
//     at `fill_rate` up, `exhaust_rate` down, never above what the vehicle's
//     supply reservoir can equalise to;
//   - hold:  unchanged (both valves closed);
//   - dump:  vented at `exhaust_rate` towards 0.
// The brake's force at the rail is linear above the return spring:
// F = k·max(0, p − p_threshold), k such that `max_pressure` gives the
// vehicle's brake mass × `max_pressure_deceleration` over its wheelsets.
// Air (isothermal, volumes as free air at atmospheric pressure): a rise Δp
// draws V_cyl·Δp/p_atm from the vehicle's reservoir, whose pressure falls by
// V_cyl·Δp/V_res; a dump vents V_cyl·Δp/p_atm; the reservoir recharges at
// `charging_rate` up to `reservoir_pressure`. So long WSP activity can empty
// it, and a reservoir below the target limits the brake.
// The safety timer (EN 15595 §5.1.4) re-applies a channel whose valves have
// held or dumped for longer than `safety_timer` and inhibits its WSP until
// standstill. A channel that has dumped for `dynamic_isolation_time` with the
// wheel still sliding has vented its friction brake: what holds the wheel in
// slide is its dynamic brake, which is isolated until standstill (without
// this a motored wheel slides on under the dynamic brake alone, between the
// controller's recovery slide and the paper's isolation slide, until the
// safety timer re-applies the friction brake and locks it, docs/wsp.md §2); wheel rotation monitoring (§5.1.7) raises
// an alarm when a channel's slowest wheel turns at under `rotation_fraction` of the reference for longer than
// `rotation_time`.
#pragma once

#include <algorithm>

#include "core/fields.hpp"
#include "core/ranges.hpp"

namespace labrador {

// The command of a channel's valve pair (hold valve, dump valve).
enum class WspValve { apply, hold, dump };

inline constexpr double atmospheric_pressure = 101325.0;  // [Pa], ISO 2533 sea level

struct WspValveParams {
  bool operator==(const WspValveParams&) const = default;
  bool enabled = false;
  double fill_rate = 1.5e5;                // cylinder pressure rise while applying [Pa/s]
  double exhaust_rate = 8.0e5;             // cylinder pressure fall while dumping [Pa/s]
  double max_pressure = 3.8e5;             // cylinder gauge pressure at full demand [Pa]
  double threshold_pressure = 0.3e5;       // gauge pressure before the blocks or pads bear [Pa]
  double max_pressure_deceleration = 1.5;  // the vehicle's friction-brake deceleration at max_pressure [m/s²]
  double cylinder_volume = 4.0e-3;         // cylinders and pipes of one wheelset [m³]
  double reservoir_volume = 0.1;           // brake supply reservoir of the vehicle [m³]
  double reservoir_pressure = 7.0e5;       // its charged gauge pressure [Pa]
  double charging_rate = 0.05e5;           // its recharge from the main reservoir pipe [Pa/s]
  double safety_timer = 7.0;               // longest continuous hold or dump [s]
  double dynamic_isolation_time = 1.5;     // a dump this long isolates the channel's dynamic brake [s]
  double rotation_fraction = 0.1;          // wheel rotation monitoring: slowest wheel / reference [1]
  double rotation_time = 2.0;              // … for longer than this [s]
};

template <class V>
void visit(V& v, WspValveParams& p) {
  constexpr std::string_view est = "estimate, docs/wsp.md §2 (EN 15595 gives no public figure)";
  v.flag(p.enabled,
         {"enabled", Dimension::dimensionless,
          "Model the WSP valves, brake-cylinder pressure and air supply (else the paper's lags)", "docs/wsp.md §2"});
  v.quantity(p.fill_rate, {"fill_rate", Dimension::pressure_rate, "Cylinder pressure rise while applying", est},
             between(1e3, 1e7, "brake cylinders fill to 4 bar in 0.5-10 s"));
  v.quantity(p.exhaust_rate, {"exhaust_rate", Dimension::pressure_rate, "Cylinder pressure fall while dumping", est},
             between(1e3, 1e7, "WSP dump valves vent a cylinder in 0.2-2 s"));
  v.quantity(p.max_pressure, {"max_pressure", Dimension::pressure, "Cylinder gauge pressure at full demand", est},
             between(1e4, 1e6, "passenger brake cylinders work at 2-5 bar"));
  v.quantity(p.threshold_pressure,
             {"threshold_pressure", Dimension::pressure, "Gauge pressure before the pads bear (return spring)", est},
             between(0.0, 2e5, "return springs take a few tenths of a bar"));
  v.check(p.threshold_pressure < p.max_pressure, "threshold_pressure", "threshold_pressure < max_pressure");
  v.quantity(p.max_pressure_deceleration,
             {"max_pressure_deceleration", Dimension::acceleration,
              "Deceleration of the vehicle's brake mass by its friction brake at max_pressure", est},
             above(0.0, 5.0, "friction brakes give at most ~0.3 g"));
  v.quantity(p.cylinder_volume,
             {"cylinder_volume", Dimension::volume, "Brake cylinders and their pipes, per wheelset", est},
             above(0.0, 0.1, "a wheelset's cylinders hold a few litres"));
  v.quantity(p.reservoir_volume, {"reservoir_volume", Dimension::volume, "Brake supply reservoir of the vehicle", est},
             above(0.0, 2.0, "supply reservoirs hold 50-300 L"));
  v.quantity(p.reservoir_pressure,
             {"reservoir_pressure", Dimension::pressure, "Charged gauge pressure of the supply reservoir", est},
             between(1e5, 1.2e6, "main reservoir pipes run at 7-10 bar"));
  v.check(p.max_pressure < p.reservoir_pressure, "max_pressure", "max_pressure < reservoir_pressure");
  v.quantity(p.charging_rate,
             {"charging_rate", Dimension::pressure_rate, "Recharge of the supply reservoir (0: none)", est},
             between(0.0, 1e6, "a choked feed recharges a reservoir at well under 1 bar/s"));
  v.quantity(p.safety_timer,
             {"safety_timer", Dimension::time,
              "Longest continuous hold or dump before the brake is re-applied (EN 15595 §5.1.4)",
              "7 s: Open Rails (PR #444, 2021); EN 15595's value is not public"},
             between(0.5, 60.0, "safety timers act after seconds, not minutes"));
  v.quantity(p.dynamic_isolation_time,
             {"dynamic_isolation_time", Dimension::time,
              "A continuous dump this long isolates the channel's dynamic brake until standstill",
              "estimate: a vented cylinder lets a wheel spin up within 1 s on the lowest adhesion; docs/wsp.md §2"},
             between(0.1, 60.0, "seconds"));
  v.check(p.dynamic_isolation_time < p.safety_timer, "dynamic_isolation_time",
          "a dynamic_isolation_time shorter than safety_timer");
  v.quantity(p.rotation_fraction,
             {"rotation_fraction", Dimension::dimensionless,
              "Wheel rotation monitoring: alarm when a wheel turns at under this fraction of the reference", est},
             above(0.0, 1.0, "a fraction of the train speed"));
  v.quantity(p.rotation_time, {"rotation_time", Dimension::time, "… for longer than this (EN 15595 §5.1.7)", est},
             between(0.0, 60.0, "a monitor acts within seconds"));
}

// The air of one vehicle: its supply reservoir and what has gone through it.
struct AirSupplyState {
  double reservoir_pressure = 0.0;  // gauge [Pa]
  double lowest_pressure = 0.0;     // over the run [Pa]
  double air_used = 0.0;            // drawn by its cylinders, free air [m³]
  double air_dumped = 0.0;          // vented by WSP dumps, free air [m³]
  double air_released = 0.0;        // vented by the relay valve as the demand fell, free air [m³]
  double air_charged = 0.0;         // recharged from the main reservoir pipe, free air [m³]
};

[[nodiscard]] inline AirSupplyState initial_air_supply(const WspValveParams& p) noexcept {
  return {p.reservoir_pressure, p.reservoir_pressure, 0.0, 0.0, 0.0, 0.0};
}

// The relay valve's cylinder target for a brake force demanded at the rail
// [N], with k the brake's force per pascal above the threshold [N/Pa].
[[nodiscard]] inline double valve_target_pressure(const WspValveParams& p, double force_per_pressure,
                                                  double force) noexcept {
  if (force <= 0.0) return 0.0;
  return std::min(p.max_pressure, p.threshold_pressure + force / force_per_pressure);
}

// The brake's force at the rail at cylinder pressure `pressure` [N].
[[nodiscard]] inline double cylinder_force(const WspValveParams& p, double force_per_pressure,
                                           double pressure) noexcept {
  return force_per_pressure * std::max(0.0, pressure - p.threshold_pressure);
}

// One step of the reservoir's recharge.
void air_supply_update(const WspValveParams& p, double dt, AirSupplyState& air) noexcept;

// One step of a wheelset's cylinder under its channel's command; draws from
// and vents to `air`. Returns the new cylinder pressure [Pa].
[[nodiscard]] double cylinder_update(const WspValveParams& p, WspValve command, double target, double pressure,
                                     double dt, AirSupplyState& air) noexcept;

}  // namespace labrador
