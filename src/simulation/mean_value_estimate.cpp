#include "simulation/mean_value_estimate.hpp"

#include <cmath>

namespace labrador {

MeanValueEstimate en14531_mean_value(const Scenario& scenario, const Model& model) noexcept {
  const FrictionBrakeParams& brake = scenario.train.vehicles.front().wheelset.friction_brake;
  const double t_a = brake.dead_time + brake.apply_time_constant * std::log(10.0 / 9.0);
  const double t_b = brake.apply_time_constant * std::log(9.0);
  MeanValueEstimate e;
  e.response_time = t_a + 0.5 * t_b;
  e.deceleration = model.brake_demand.demand(0.0, 0.0);
  const double v = scenario.environment.initial_speed;
  e.stopping_distance = v * e.response_time + v * v / (2.0 * e.deceleration);
  return e;
}

}  // namespace labrador
