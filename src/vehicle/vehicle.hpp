// vehicle/vehicle.hpp — Vehicle module, paper §2.3 and eqs. (1)–(4).
//
// A vehicle carries any number of wheelsets (default 4 on two bogies). It
// places them (eqs. 2–3, or an explicit list), finds its geometric centre for
// the gradient (eq. 4), and splits its brake force demand between the dynamic
// brake and the friction brake of each wheelset. Load transfer (§2.3) comes
// with the next issue; here each wheelset carries an equal share of the weight.
#pragma once

#include <string>
#include <vector>

#include "core/fields.hpp"
#include "wheelset/dynamic_brake.hpp"
#include "wheelset/wheelset.hpp"

namespace labrador {

struct VehicleParams {
  std::string name = "car";
  double mass = 38500.0;            // M [kg]
  double length = 22.57;            // Vl [m], eq. (1)
  double spacing = 0.64;            // Vs [m], eq. (1): gap to the next vehicle
  double wheelset_spacing = 2.6;    // Ws [m], eq. (2): bogie wheelbase
  double bogie_spacing = 16.0;      // Bs [m], eq. (3): bogie centres
  std::vector<double> wheelset_positions;  // explicit distances behind the first wheelset [m]
  WheelsetParams wheelset;
  DynamicBrakeParams dynamic_brake;
};

template <class V>
void visit(V& v, VehicleParams& p) {
  v.text(p.name, {"name", Dimension::dimensionless, "Vehicle name for outputs", "user"});
  v.quantity(p.mass, {"mass", Dimension::mass, "Vehicle mass M (eq. 5)", "preset"}, positive);
  v.quantity(p.length, {"length", Dimension::length, "Vehicle length Vl (eq. 1)", "preset"}, positive);
  v.quantity(p.spacing, {"spacing", Dimension::length, "Vehicle spacing Vs to the next vehicle (eq. 1)", "preset"},
             non_negative);
  v.quantity(p.wheelset_spacing, {"wheelset_spacing", Dimension::length, "Wheelset spacing Ws (eq. 2)", "preset"},
             positive);
  v.quantity(p.bogie_spacing, {"bogie_spacing", Dimension::length, "Bogie spacing Bs (eq. 3)", "preset"}, positive);
  v.check(p.bogie_spacing > p.wheelset_spacing, "bogie_spacing", "bogie_spacing > wheelset_spacing");
  v.quantity_list(p.wheelset_positions, {"wheelset_positions", Dimension::length,
                                         "Explicit wheelset distances behind the first wheelset, starting at 0 "
                                         "(empty: 4 wheelsets by eqs. 2–3)",
                                         "user"},
                  non_negative);
  v.table(p.wheelset, {"wheelset", Dimension::dimensionless, "Every wheelset of this vehicle", "paper §2.4"});
  v.table(p.dynamic_brake, {"dynamic_brake", Dimension::dimensionless, "Dynamic brake", "paper §2.6, §3.8"});
}

// Wheelset distances behind the vehicle's first wheelset, eqs. (2)–(3).
std::vector<double> wheelset_offsets(const VehicleParams& p);

// Distance of the geometric centre behind the first wheelset, eq. (4)
// (midway between the first and last wheelsets: (Ws + Bs)/2 for four).
double centre_offset(const VehicleParams& p);

// §2.3: a wheelset's brake force demand split between dynamic and friction
// brake. The dynamic brake takes what its effort curve allows at speed V; the
// friction brake supplies the remainder (§3.8, local blending).
struct BrakeSplit {
  double dynamic_force = 0.0;   // at the rail [N]
  double friction_force = 0.0;  // at the rail [N]
};
[[nodiscard]] inline BrakeSplit split_brake_demand(const DynamicBrakeParams& db, double dynamic_share,
                                                   double force_demand, double train_speed) noexcept {
  BrakeSplit s;
  if (db.enabled && dynamic_share > 0.0) {
    const double available = dynamic_share * db.max_force * dynamic_brake_effort_fraction(db, train_speed);
    s.dynamic_force = force_demand < available ? force_demand : available;
  }
  s.friction_force = force_demand - s.dynamic_force;
  return s;
}

}  // namespace labrador
