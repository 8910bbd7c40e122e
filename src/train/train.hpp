// train/train.hpp — Train module, paper §2.2, §3.1.1 and §3.4.
//
// A rigid train of any number of vehicles (the paper stops at four). It
// computes the Davis drag (eq. 12) and the gradient force of each vehicle at
// its geometric centre (eq. 13), the train's acceleration from eq. (5)
// summed over all vehicles, and allocates the driver's brake demand to the
// vehicles. Allocation here is by mass: each vehicle is asked for the
// demanded deceleration times its own (equivalent) mass, so every vehicle
// brakes at the same rate; state-dependent reallocation comes next.
#pragma once

#include <vector>

#include "core/constants.hpp"
#include "core/fields.hpp"
#include "vehicle/vehicle.hpp"

namespace labrador {

// eq. (12): F_w = A + B·v + C·v², for the whole train.
struct DavisParams {
  double A = 0.0;  // [N]
  double B = 0.0;  // [N/(m/s)]
  double C = 0.0;  // [N/(m/s)²]
};

struct TrainParams {
  std::vector<VehicleParams> vehicles{VehicleParams{}};
  DavisParams davis;
  // Whether a %g demand is the deceleration of the whole train including its
  // rotating masses (brake force = demand × (M + ΣJ/R²)), or a brake force
  // per unit static mass (brake force = demand × M).
  bool rotating_mass_in_demand = true;
};

template <class V>
void visit(V& v, DavisParams& p) {
  constexpr std::string_view src = "paper eq. (12); coefficients estimates (physics.md §4.4)";
  v.quantity(p.A, {"A", Dimension::force, "Davis A: constant resistance", src}, non_negative);
  v.quantity(p.B, {"B", Dimension::force_per_speed, "Davis B: resistance per speed", src}, non_negative);
  v.quantity(p.C, {"C", Dimension::force_per_speed_squared, "Davis C: resistance per speed squared", src}, non_negative);
}

template <class V>
void visit(V& v, TrainParams& p) {
  v.table_list(p.vehicles, {"vehicles", Dimension::dimensionless, "Vehicles from the front of the train", "paper §2.2"});
  v.table(p.davis, {"davis", Dimension::dimensionless, "Davis drag of the whole train", "paper §3.4"});
  v.flag(p.rotating_mass_in_demand, {"rotating_mass_in_demand", Dimension::dimensionless,
                                     "A %g demand includes an allowance for rotating mass", "choice, docs/model.md §3.5"});
}

[[nodiscard]] inline double davis_drag(const DavisParams& p, double speed) noexcept {
  return p.A + (p.B + p.C * speed) * speed;
}

// eq. (13): F_grad = M·g·i (small-angle form, as the paper).
[[nodiscard]] inline double gradient_force(double mass, double gradient) noexcept {
  return mass * standard_gravity * gradient;
}

// Distance of each vehicle's first wheelset behind the train's, eq. (1)
// generalised to vehicles of different lengths: Σ (Vl + Vs) of those in front.
std::vector<double> vehicle_offsets(const TrainParams& p);

}  // namespace labrador
