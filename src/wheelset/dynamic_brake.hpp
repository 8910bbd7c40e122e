// wheelset/dynamic_brake.hpp — Dynamic brake module, paper §2.6 and §3.8.
//
// Effort curve (Fig. 8) of the maximum dynamic brake force at the rail:
//   v < S_fade:            fades linearly to 0 at standstill;
//   S_fade ≤ v < S_base:   F_max;
//   v ≥ S_base:            falls with speed squared to α·F_max at S_top.
// (The paper's third band reads "v ≥ S_fade", a misprint for S_base.) The
// paper gives no formula for the third band beyond "reduces with speed
// squared"; we use F = c1 + c2/v², the form that is continuous at S_base and
// equals α·F_max at S_top for any α; above S_top it stays α·F_max.
// Torque is proportional to demand with negligible delay (§2.6).
#pragma once

#include <vector>

#include "core/fields.hpp"
#include "core/ranges.hpp"

namespace labrador {

struct DynamicBrakeParams {
  bool operator==(const DynamicBrakeParams&) const = default;
  bool enabled = false;
  double max_force = 0.0;              // F_max,dynamic at the rail for the whole vehicle [N]
  double fade_speed = 2.5;             // S_fade [m/s] (9 km/h)
  double base_speed = 20.0;            // S_base [m/s] (72 km/h)
  double top_speed = 44.7;             // S_top [m/s] (100 mph)
  double alpha = 0.4;                  // α: fraction of F_max left at S_top [1]
  std::vector<int> motored_wheelsets;  // 1-based indices of the wheelsets it acts on (empty: all)
};

template <class V>
void visit(V& v, DynamicBrakeParams& p) {
  constexpr std::string_view src = "paper §3.8; values estimates (docs/sources.md §4.6)";
  v.flag(p.enabled, {"enabled", Dimension::dimensionless, "Dynamic brake fitted and in use", "paper §2.6"});
  v.quantity(p.max_force,
             {"max_force", Dimension::force, "Maximum dynamic brake force at the rail, whole vehicle", src},
             between(0.0, 1e6, "the strongest locomotives brake electrically with ~300 kN"));
  v.quantity(p.fade_speed, {"fade_speed", Dimension::speed, "S_fade: below it the effort fades linearly to 0", src},
             train_speed_range);
  v.quantity(p.base_speed,
             {"base_speed", Dimension::speed, "S_base: above it the effort falls with speed squared", src},
             train_speed_range);
  v.quantity(p.top_speed, {"top_speed", Dimension::speed, "S_top: top (design) speed", src}, train_speed_range);
  v.quantity(p.alpha, {"alpha", Dimension::dimensionless, "α: fraction of max_force available at S_top", src},
             above(0.0, 1.0, "a fraction of max_force"));
  v.integer_list(p.motored_wheelsets,
                 {"motored_wheelsets", Dimension::dimensionless,
                  "1-based wheelset numbers of the motored axles (empty: all)", "vehicle make-up"},
                 1, max_vehicle_wheelsets);
  v.check(p.fade_speed <= p.base_speed, "base_speed", "fade_speed ≤ base_speed");
  v.check(p.base_speed < p.top_speed, "top_speed", "base_speed < top_speed");
}

// Maximum dynamic brake force of the curve at speed v ≥ 0, as a multiple of
// F_max (so that a vehicle's share per wheelset scales it).
[[nodiscard]] inline double dynamic_brake_effort_fraction(const DynamicBrakeParams& p, double v) noexcept {
  if (v < p.fade_speed) return v > 0.0 ? v / p.fade_speed : 0.0;
  if (v < p.base_speed) return 1.0;
  if (v >= p.top_speed) return p.alpha;
  // F/F_max = c1 + c2/v² through (S_base, 1) and (S_top, α).
  const double inv_b2 = 1.0 / (p.base_speed * p.base_speed);
  const double inv_t2 = 1.0 / (p.top_speed * p.top_speed);
  const double c2 = (1.0 - p.alpha) / (inv_b2 - inv_t2);
  const double c1 = 1.0 - c2 * inv_b2;
  return c1 + c2 / (v * v);
}

}  // namespace labrador
