// vehicle/vehicle.hpp — Vehicle module, paper §2.3 and eqs. (1)–(4).
//
// A vehicle carries any number of wheelsets (default 4 on two bogies). Here:
// its parameters, the placement of its wheelsets (eqs. 2–3, or an explicit
// list) and its geometric centre for the gradient (eq. 4); its WSP channels
// and sanders are configured here for all its wheelsets. The blending law
// (blending.hpp) and the load transfer (load_transfer.hpp) are its other
// parts; simulation/step.cpp calls them for every vehicle (blending_stage,
// load_stage), splitting its demand between the dynamic and friction brakes
// of its wheelsets.
#pragma once

#include <string>
#include <vector>

#include "core/fields.hpp"
#include "core/ranges.hpp"
#include "vehicle/load_transfer.hpp"
#include "wheelset/dynamic_brake.hpp"
#include "wheelset/sander.hpp"
#include "wheelset/wheelset.hpp"
#include "wheelset/wsp.hpp"

namespace labrador {

struct VehicleParams {
  std::string name = "car";
  double mass = 38500.0;                   // M [kg]
  double length = 22.57;                   // Vl [m], eq. (1)
  double spacing = 0.64;                   // Vs [m], eq. (1): gap to the next vehicle
  double wheelset_spacing = 2.6;           // Ws [m], eq. (2): bogie wheelbase
  double bogie_spacing = 16.0;             // Bs [m], eq. (3): bogie centres
  std::vector<double> wheelset_positions;  // explicit distances behind the first wheelset [m]
  WheelsetParams wheelset;
  DynamicBrakeParams dynamic_brake;
  WspParams wsp;
  SanderParams sander;
  LoadTransferParams load_transfer;
};

template <class V>
void visit(V& v, VehicleParams& p) {
  v.text(p.name, {"name", Dimension::dimensionless, "Vehicle name for outputs", "user"});
  v.quantity(p.mass, {"mass", Dimension::mass, "Vehicle mass M (eq. 5)", "preset"},
             between(1000.0, 2e5, "rail vehicles weigh 1 t to ~180 t, the heaviest locomotives"));
  v.quantity(p.length, {"length", Dimension::length, "Vehicle length Vl (eq. 1)", "preset"},
             between(1.0, 50.0, "rail vehicles are 3-35 m long; no loading gauge allows 50 m"));
  v.quantity(p.spacing, {"spacing", Dimension::length, "Vehicle spacing Vs to the next vehicle (eq. 1)", "preset"},
             between(0.0, 10.0, "couplers and buffers span ~0.5-2 m between bodies"));
  v.quantity(p.wheelset_spacing, {"wheelset_spacing", Dimension::length, "Wheelset spacing Ws (eq. 2)", "preset"},
             between(0.5, 20.0, "bogie wheelbases are 1.8-3 m; two-axle wagons up to ~10 m"));
  v.quantity(p.bogie_spacing, {"bogie_spacing", Dimension::length, "Bogie spacing Bs (eq. 3)", "preset"},
             between(1.0, 40.0, "bogie centres are 10-20 m apart, within a vehicle"));
  v.check(p.bogie_spacing > p.wheelset_spacing, "bogie_spacing", "bogie_spacing > wheelset_spacing");
  v.quantity_list(p.wheelset_positions,
                  {"wheelset_positions", Dimension::length,
                   "Explicit wheelset distances behind the first wheelset, starting at 0 "
                   "(empty: 4 wheelsets by eqs. 2–3)",
                   "user"},
                  between(0.0, 50.0, "within a vehicle, at most 50 m long"));
  v.check(p.wheelset_positions.size() <= static_cast<std::size_t>(max_vehicle_wheelsets), "wheelset_positions",
          "at most 16 wheelsets in one vehicle (eight-axle locomotives have the most)");
  v.table(p.wheelset, {"wheelset", Dimension::dimensionless, "Every wheelset of this vehicle", "paper §2.4"});
  v.table(p.dynamic_brake, {"dynamic_brake", Dimension::dimensionless, "Dynamic brake", "paper §2.6, §3.8"});
  v.table(p.wsp, {"wsp", Dimension::dimensionless, "Wheel slide protection", "paper §2.7, §3.6"});
  v.table(p.sander, {"sander", Dimension::dimensionless, "Sanders", "paper §2.8, §3.7"});
  v.table(p.load_transfer, {"load_transfer", Dimension::dimensionless, "Load transfer", "paper §2.3"});
}

// Wheelset distances behind the vehicle's first wheelset, eqs. (2)–(3).
std::vector<double> wheelset_offsets(const VehicleParams& p);

// Distance of the geometric centre behind the first wheelset, eq. (4)
// (midway between the first and last wheelsets: (Ws + Bs)/2 for four).
double centre_offset(const VehicleParams& p);

}  // namespace labrador
