// vehicle/blending.hpp — brake blending, paper §3.8.
//
// The share of the brake demand given to the dynamic brake, as a function of
// the train speed known to the vehicle (the WSP reference: true or
// estimated), is a user curve; the friction brake supplies the remainder. The
// paper notes the distribution "can be done locally for each motored
// wheelset or in more sophisticated ways (e.g. at each vehicle or at each
// unit)"; all three are offered:
//   wheelset: each motored wheelset blends its own demand;
//   vehicle:  a vehicle's dynamic brakes take the curve's share of the whole
//             vehicle's demand; the friction remainder is shared by all its
//             wheelsets;
//   train:    the train's dynamic brakes take the curve's share of the whole
//             train's demand; the remainder is allocated to vehicles by mass.
// A wheelset's dynamic brake never exceeds its effort curve (dynamic_brake.hpp)
// and gives nothing once isolated.
#pragma once

#include <vector>

#include "core/fields.hpp"
#include "core/ranges.hpp"

namespace labrador {

enum class BlendingScope { wheelset, vehicle, train };

inline constexpr Choice<BlendingScope> blending_scope_choices[] = {
    {"wheelset", BlendingScope::wheelset, "locally per motored wheelset"},
    {"vehicle", BlendingScope::vehicle, "per vehicle"},
    {"train", BlendingScope::train, "over the whole train"},
};

struct BlendPoint {
  bool operator==(const BlendPoint&) const = default;
  double speed = 0.0;             // [m/s]
  double dynamic_fraction = 1.0;  // share of the demand asked of the dynamic brake [1]
};

struct BlendingParams {
  bool operator==(const BlendingParams&) const = default;
  BlendingScope scope = BlendingScope::wheelset;
  std::vector<BlendPoint> curve;  // piecewise linear in speed, held beyond its ends; empty: 1 at every speed
};

template <class V>
void visit(V& v, BlendPoint& p) {
  v.quantity(p.speed, {"speed", Dimension::speed, "Train speed of this point", "user"}, train_speed_or_zero_range);
  v.quantity(
      p.dynamic_fraction,
      {"dynamic_fraction", Dimension::dimensionless, "Share of the brake demand asked of the dynamic brake", "user"},
      between(0.0, 1.0, "a share of the demand"));
}

template <class V>
void visit(V& v, BlendingParams& p) {
  v.choice(p.scope, {"scope", Dimension::dimensionless, "Where dynamic and friction brake are blended", "paper §3.8"},
           std::span<const Choice<BlendingScope>>(blending_scope_choices));
  v.table_list(p.curve,
               {"curve", Dimension::dimensionless,
                "Dynamic share against speed, increasing speeds (empty: all to the dynamic brake)", "paper §3.8"});
}

// The curve's dynamic share at speed v.
[[nodiscard]] inline double blending_fraction(const BlendingParams& p, double v) noexcept {
  if (p.curve.empty()) return 1.0;
  if (v <= p.curve.front().speed) return p.curve.front().dynamic_fraction;
  for (std::size_t i = 1; i < p.curve.size(); ++i) {
    const BlendPoint& a = p.curve[i - 1];
    const BlendPoint& b = p.curve[i];
    if (v <= b.speed)
      return a.dynamic_fraction + (b.dynamic_fraction - a.dynamic_fraction) * (v - a.speed) / (b.speed - a.speed);
  }
  return p.curve.back().dynamic_fraction;
}

}  // namespace labrador
