// wheelset/wsp.hpp — Wheel slide protection of the WSP & friction brake module, paper §2.7, §3.6.
//
// One controller channel per wheelset, or per bogie (both wheelsets of a bogie
// share a channel and act on the largest slide). Each controller sample it
//   - measures wheel slide s = (V_ref − ωR)/V_ref from its wheel speed and a
//     reference train speed: the true speed (the paper's "perfect
//     knowledge"), an estimate from the vehicle's wheels (estimator below),
//     or a Doppler radar's ground speed with its errors (wsp_radar.hpp);
//   - runs the paper's two-state controller: RELEASE when the slide exceeds
//     `release_slide` for longer than `release_time`; once it is below
//     `reapply_slide` for longer than `reapply_time`, re-APPLY to the demanded
//     level after `reapply_delay`. With an estimated reference, "below the
//     slide threshold" also requires the wheel to have stopped accelerating
//     (surface acceleration under `recovery_acceleration`), as real WSP does:
//     when every wheel slides the estimate falls with them, and only a wheel
//     allowed to spin up fully brings it back to train speed. (With perfect
//     knowledge the slide alone shows re-adhesion; the extra wait would cost
//     adhesion.) The brake cylinder follows the pneumatic lags of
//     friction_brake.hpp;
//   - requests sanding (sand_trigger_slide for sand_trigger_time; off as soon
//     as the slide falls below sand_stop_slide, §3.7) and isolates the
//     dynamic brake on excessive slide (isolation_slide for isolation_time;
//     latched until the train stops, §2.6).
// Slide monitoring always runs (it drives the sander and the isolation);
// `enabled` says whether WSP acts on the friction brake.
// `controller` picks another controller of the library (wsp_controllers.hpp)
// and `valves` the valves and air as fitted (wsp_valves.hpp); their defaults
// are the paper's controller and lags. `diameter_errors` are the errors of
// the wheel diameters the WSP is set up with (EN 15595 §5.1.6): each
// wheelset's speed is measured as ωR·(1 + error).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "core/fields.hpp"
#include "core/ranges.hpp"
#include "wheelset/wsp_controllers.hpp"
#include "wheelset/wsp_radar.hpp"
#include "wheelset/wsp_valves.hpp"

namespace labrador {

enum class WspReference { true_speed, estimated, train, radar };
enum class WspChannel { wheelset, bogie };

inline constexpr Choice<WspReference> wsp_reference_choices[] = {
    {"true", WspReference::true_speed, "perfect knowledge of train speed (paper §3.6)"},
    {"estimated", WspReference::estimated, "from the vehicle's wheel speeds (fastest wheel, deceleration-limited)"},
    {"train", WspReference::train,
     "from every wheel of the train (fastest wheel, deceleration-limited), as a train-wide WSP shares them"},
    {"radar", WspReference::radar,
     "a Doppler radar's ground speed with its errors (wsp.radar); the wheels' estimate below its minimum speed"},
};
inline constexpr Choice<WspChannel> wsp_channel_choices[] = {
    {"wheelset", WspChannel::wheelset, "one channel per wheelset"},
    {"bogie", WspChannel::bogie, "one channel per bogie (largest slide of its two wheelsets)"},
};

struct WspParams {
  bool operator==(const WspParams&) const = default;
  bool enabled = false;
  WspController controller = WspController::paper;
  WspReference reference = WspReference::true_speed;
  WspChannel channel = WspChannel::wheelset;
  double sample_period = 0.01;          // controller sample period [s]
  double release_slide = 0.08;          // [1]
  double release_time = 0.02;           // [s]
  double reapply_slide = 0.04;          // [1]
  double reapply_time = 0.02;           // [s]
  double reapply_delay = 0.0;           // [s]
  double recovery_acceleration = 0.5;   // wheel surface acceleration below which a wheel has re-adhered [m/s²]
  double sand_trigger_slide = 0.05;     // [1]
  double sand_trigger_time = 0.1;       // [s]
  double sand_stop_slide = 0.01;        // [1]
  double isolation_slide = 0.15;        // [1]
  double isolation_time = 0.3;          // [s]
  double estimator_deceleration = 1.5;  // fastest fall of the estimated reference speed [m/s²]
  std::vector<double> diameter_errors;  // per wheelset of the vehicle: relative error of the WSP's diameter [1]
  SlipDecelerationParams slip_deceleration;
  PeakSeekingParams peak_seeking;
  WspValveParams valves;
  std::string plugin;          // controller = "plugin": its shared library, relative to the scenario file
  std::string plugin_options;  // given to its create() for each channel
  double plugin_budget = 1.0;  // wall time one call may take [s]
  RadarParams radar;
};

template <class V>
void visit(V& v, WspParams& p) {
  constexpr std::string_view src = "paper §3.6; values tuned, docs/model.md §3.6";
  v.flag(p.enabled,
         {"enabled", Dimension::dimensionless, "WSP releases and re-applies the friction brake", "paper §2.7"});
  v.choice(p.controller, {"controller", Dimension::dimensionless, "WSP controller", "docs/wsp.md §3"},
           std::span<const Choice<WspController>>(wsp_controller_choices));
  v.choice(p.reference, {"reference", Dimension::dimensionless, "Reference train speed for the slide", "paper §3.6"},
           std::span<const Choice<WspReference>>(wsp_reference_choices));
  v.choice(p.channel, {"channel", Dimension::dimensionless, "Controller channels", "UIC 541-05 practice"},
           std::span<const Choice<WspChannel>>(wsp_channel_choices));
  v.quantity(p.sample_period, {"sample_period", Dimension::time, "Controller sample period", src},
             between(1e-4, 1.0, "WSP controllers sample every 5-50 ms"));
  v.quantity(p.release_slide,
             {"release_slide", Dimension::dimensionless, "Slide above which the brake is released", src}, slide_ratio);
  v.quantity(p.release_time, {"release_time", Dimension::time, "… for longer than this", src}, controller_time);
  v.quantity(p.reapply_slide,
             {"reapply_slide", Dimension::dimensionless, "Slide below which the brake is re-applied", src},
             slide_ratio);
  v.quantity(p.reapply_time, {"reapply_time", Dimension::time, "… for longer than this", src}, controller_time);
  v.quantity(p.reapply_delay, {"reapply_delay", Dimension::time, "Delay before re-applying to the demanded level", src},
             controller_time);
  v.quantity(p.recovery_acceleration,
             {"recovery_acceleration", Dimension::acceleration,
              "Estimated reference: re-apply only once the wheel's surface acceleration is below this", src},
             above(0.0, 100.0, "a recovering wheel's surface accelerates at a few m/s², < 10 g"));
  v.check(p.reapply_slide <= p.release_slide, "reapply_slide", "reapply_slide ≤ release_slide");
  v.quantity(p.sand_trigger_slide,
             {"sand_trigger_slide", Dimension::dimensionless, "Slide that requests sanding", "paper §3.7"},
             slide_ratio);
  v.quantity(p.sand_trigger_time, {"sand_trigger_time", Dimension::time, "… for longer than this", "paper §3.7"},
             controller_time);
  v.quantity(p.sand_stop_slide,
             {"sand_stop_slide", Dimension::dimensionless, "Creepage below which sanding stops", "paper §3.7"},
             slide_ratio);
  v.quantity(p.isolation_slide,
             {"isolation_slide", Dimension::dimensionless,
              "Excessive slide that isolates the dynamic brake until the stop", "paper §2.6"},
             slide_ratio);
  v.quantity(p.isolation_time, {"isolation_time", Dimension::time, "… for longer than this", "paper §2.6"},
             controller_time);
  v.quantity(p.estimator_deceleration,
             {"estimator_deceleration", Dimension::acceleration,
              "Fastest fall of the estimated reference speed while all wheels slide", "choice, docs/model.md §3.6"},
             above(0.0, 10.0, "a train decelerates at < 0.3 g; 10 m/s² is a bound on any estimate"));
  v.quantity_list(p.diameter_errors,
                  {"diameter_errors", Dimension::dimensionless,
                   "Per wheelset: relative error of the wheel diameter the WSP measures with (EN 15595 §5.1.6; "
                   "empty: none)",
                   "user; docs/wsp.md §2"},
                  between(-0.05, 0.05, "wheels wear by a few % of their diameter before reprofiling"));
  v.table(p.slip_deceleration, {"slip_deceleration", Dimension::dimensionless,
                                "Parameters of controller = \"slip_deceleration\"", "docs/wsp.md §3.2"});
  v.table(p.peak_seeking, {"peak_seeking", Dimension::dimensionless, "Parameters of controller = \"peak_seeking\"",
                           "docs/wsp.md §3.3"});
  v.table(p.valves,
          {"valves", Dimension::dimensionless, "Valves, brake cylinders and air as fitted", "docs/wsp.md §2"});
  v.text(p.plugin, {"plugin", Dimension::dimensionless,
                    "controller = \"plugin\": the shared library, relative to the scenario file",
                    "user; docs/wsp.md \"Plug-in controllers\""});
  v.check(p.controller != WspController::plugin || !p.plugin.empty(), "plugin",
          "a shared library (wsp.plugin = \"path.so\") with controller = \"plugin\"");
  v.check(p.controller == WspController::plugin || p.plugin.empty(), "plugin",
          "no plug-in unless controller = \"plugin\"");
  v.text(p.plugin_options, {"plugin_options", Dimension::dimensionless,
                            "Options text given to the plug-in's create() for each channel", "user"});
  v.quantity(p.plugin_budget,
             {"plugin_budget", Dimension::time,
              "Wall time one plug-in call may take before the run is abandoned (hang guard; generous for a loaded "
              "machine: a controller's sample takes microseconds)",
              "choice, docs/wsp.md \"Plug-in controllers\""},
             between(1e-4, 60.0, "a sample must end well within seconds"));
  v.table(p.radar,
          {"radar", Dimension::dimensionless, "The radar of reference = \"radar\": its errors", "docs/wsp.md §2.6"});
  v.check(!p.valves.enabled || p.slip_deceleration.refill_hold < p.valves.safety_timer, "slip_deceleration.refill_hold",
          "a re-fill hold shorter than valves.safety_timer");
  v.check(!p.valves.enabled || p.slip_deceleration.max_hold < p.valves.safety_timer, "slip_deceleration.max_hold",
          "a hold time shorter than valves.safety_timer");
  v.check(!p.valves.enabled || p.reapply_time + p.reapply_delay < p.valves.safety_timer, "reapply_delay",
          "reapply_time + reapply_delay shorter than valves.safety_timer");
  v.check(!p.valves.enabled || p.peak_seeking.probe_interval < p.valves.safety_timer, "peak_seeking.probe_interval",
          "a probe interval shorter than valves.safety_timer");
}

// Discrete state of one controller channel.
struct WspState {
  bool releasing = false;
  bool reapply_pending = false;
  bool sanding_request = false;
  bool dynamic_brake_isolated = false;  // latched until standstill
  double above_release = 0.0;           // time the slide has exceeded release_slide [s]
  double below_reapply = 0.0;           // time the slide has been under reapply_slide [s]
  double reapply_timer = 0.0;           // time since re-application was decided [s]
  double above_sand = 0.0;
  double above_isolation = 0.0;
  int releases = 0;  // WSP cycles: brake releases
  int reapplications = 0;
  // The library's controllers (wsp_controllers.hpp) and the valves as fitted.
  WspValve command = WspValve::apply;  // of the valve pair, this sample
  int phase = 0;                       // slip_deceleration: its phase (wsp.cpp)
  double phase_time = 0.0;             // time in that phase or re-fill step [s]
  int refill_step = 0;
  double previous_deceleration = 0.0;  // for the jerk [m/s²]
  double target_slide = 0.0;           // peak_seeking [1]
  double previous_slide = 0.0;
  double previous_force = 0.0;   // estimated adhesion force at the last sample [N]
  double release_held = 0.0;     // continuous hold or dump [s]
  double dump_held = 0.0;        // continuous dump [s]
  double longest_release = 0.0;  // [s]
  double dump_time = 0.0;        // time dumping [s]
  bool safety_tripped = false;   // latched until standstill
  int safety_trips = 0;
  double not_rotating = 0.0;  // time its slowest wheel has turned under rotation_fraction [s]
  bool rotation_alarm = false;
  int rotation_alarms = 0;
};

// What a channel's controller sees at a sample.
struct WspSample {
  double slide = 0.0;                         // largest slide of its wheels [1]
  double wheel_acceleration = 0.0;            // largest surface acceleration of its wheels over the period [m/s²]
  double excess_deceleration = 0.0;           // largest surface deceleration beyond the reference's [m/s²]
  double adhesion_force = 0.0;                // estimated from torques and wheel acceleration, summed [N]
  double reference_speed = 0.0;               // [m/s]
  WspValve plugin_command = WspValve::apply;  // controller = "plugin": its command this sample (step.cpp)
};

// Wheel slide measured against the reference speed; 0 at standstill.
[[nodiscard]] inline double wsp_slide(double reference_speed, double wheel_speed) noexcept {
  return reference_speed > 0.0 ? (reference_speed - wheel_speed) / reference_speed : 0.0;
}

// One controller sample of length `period` with the channel's slide and the
// largest surface acceleration of its wheels over the last period [m/s²]:
// the paper's controller and the slide monitors.
void wsp_update(const WspParams& p, double slide, double wheel_acceleration, double period, WspState& s) noexcept;

// One sample of the channel's controller (`controller`), the valves' safety
// timer and rotation monitoring (where `valves.enabled`) and the slide
// monitors; sets `s.command`.
void wsp_channel_update(const WspParams& p, const WspSample& x, double period, WspState& s) noexcept;

// The estimated reference speed of a vehicle: the fastest wheel, but falling
// no faster than `estimator_deceleration` (when every wheel slides, the
// fastest wheel too is slow; real WSP extrapolates the same way).
[[nodiscard]] inline double estimated_reference_speed(const WspParams& p, double previous, double fastest_wheel,
                                                      double dt) noexcept {
  return std::max(fastest_wheel, previous - p.estimator_deceleration * dt);
}

}  // namespace labrador
