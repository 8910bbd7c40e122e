#include "wheelset/wsp_valves.hpp"

namespace labrador {

void air_supply_update(const WspValveParams& p, double dt, AirSupplyState& air) noexcept {
  const double charged = std::min(p.charging_rate * dt, std::max(0.0, p.reservoir_pressure - air.reservoir_pressure));
  air.reservoir_pressure += charged;
  air.air_charged += p.reservoir_volume * charged / atmospheric_pressure;
}

double cylinder_update(const WspValveParams& p, WspValve command, double target, double pressure, double dt,
                       AirSupplyState& air) noexcept {
  const double v_cyl = p.cylinder_volume;
  const double v_res = p.reservoir_volume;
  switch (command) {
    case WspValve::hold:
      return pressure;
    case WspValve::dump: {
      const double vented = std::min(pressure, p.exhaust_rate * dt);
      air.air_dumped += v_cyl * vented / atmospheric_pressure;
      return pressure - vented;
    }
    case WspValve::apply:
      break;
  }
  if (target < pressure) {
    // The relay valve exhausts to a lower demand: air lost, but not a dump.
    const double vented = std::min(pressure - target, p.exhaust_rate * dt);
    air.air_released += v_cyl * vented / atmospheric_pressure;
    return pressure - vented;
  }
  // Fill: isothermal flow from the reservoir, at most to where the two equalise.
  const double equalised = (v_res * air.reservoir_pressure + v_cyl * pressure) / (v_res + v_cyl);
  const double rise = std::max(0.0, std::min({p.fill_rate * dt, target - pressure, equalised - pressure}));
  air.reservoir_pressure -= v_cyl * rise / v_res;
  air.lowest_pressure = std::min(air.lowest_pressure, air.reservoir_pressure);
  air.air_used += v_cyl * rise / atmospheric_pressure;
  return pressure + rise;
}

}  // namespace labrador
