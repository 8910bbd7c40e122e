// driver/brake_controller.hpp — Driver's brake controller, paper §3.5.
//
// A standard 4-step controller: notch 1, 2, 3 and Emergency give a train
// brake demand of 3, 6, 9 and 12 %g. A demand may also be written directly
// as a deceleration ("7.5 %g", "0.8 m/s2"). The demand is a target train
// deceleration [m/s²]; how it becomes brake force is the train module's
// allocation (train/train.hpp).
#pragma once

#include <string_view>

#include "core/constants.hpp"
#include "core/fields.hpp"
#include "core/ranges.hpp"

namespace labrador {

struct BrakeControllerParams {
  double notch_1 = 0.03 * standard_gravity;    // [m/s²]
  double notch_2 = 0.06 * standard_gravity;    // [m/s²]
  double notch_3 = 0.09 * standard_gravity;    // [m/s²] full service
  double emergency = 0.12 * standard_gravity;  // [m/s²]
};

template <class V>
void visit(V& v, BrakeControllerParams& p) {
  constexpr std::string_view src = "paper §3.5";
  v.quantity(p.notch_1, {"notch_1", Dimension::acceleration, "Train brake demand of notch 1", src}, brake_demand_range);
  v.quantity(p.notch_2, {"notch_2", Dimension::acceleration, "Train brake demand of notch 2", src}, brake_demand_range);
  v.quantity(p.notch_3, {"notch_3", Dimension::acceleration, "Train brake demand of notch 3 (full service)", src},
             brake_demand_range);
  v.quantity(p.emergency, {"emergency", Dimension::acceleration, "Train brake demand of the emergency position", src},
             brake_demand_range);
}

// "release" (0), "notch 1" … "notch 3", "emergency", or a deceleration with a
// unit ("9 %g"). Returns the demand [m/s²]; throws UnitError otherwise.
double brake_demand_from_text(const BrakeControllerParams& p, std::string_view text);

}  // namespace labrador
