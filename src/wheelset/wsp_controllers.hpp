// wheelset/wsp_controllers.hpp — the library of WSP controllers (docs/model.md §3.6, docs/wsp.md §3).
//
// Each is a named choice (`wsp.controller`) dispatched by a switch in
// wsp.cpp; each turns one channel sample into a valve command
// (wsp_valves.hpp):
//   - paper: the paper's two-state controller (wsp.hpp), release = dump;
//   - slip_deceleration: slip, wheel deceleration and jerk thresholds with
//     hold, dump and stepped re-fill phases, the structure commercial
//     microprocessor WSP describe (docs/wsp.md §3.2);
//   - peak_seeking: tracks a target slide that climbs while the estimated
//     adhesion force still rises with slide and falls once it drops: the
//     creep-force-slope idea of the re-adhesion literature (docs/wsp.md §3.3);
//   - plugin: a supplier's controller in a shared library (wsp_plugin.hpp),
//     called through a function pointer from step.cpp.
#pragma once

#include "core/fields.hpp"
#include "core/ranges.hpp"

namespace labrador {

enum class WspController { paper, slip_deceleration, peak_seeking, plugin };

inline constexpr Choice<WspController> wsp_controller_choices[] = {
    {"paper", WspController::paper, "the paper's two-state controller (§3.6)"},
    {"slip_deceleration", WspController::slip_deceleration,
     "slip, deceleration and jerk thresholds with hold, dump and stepped re-fill"},
    {"peak_seeking", WspController::peak_seeking, "tracks the slide at the adhesion peak (creep-force slope)"},
    {"plugin", WspController::plugin, "a shared library with labrador's C ABI, named by wsp.plugin (docs/wsp.md)"},
};

struct SlipDecelerationParams {
  bool operator==(const SlipDecelerationParams&) const = default;
  double hold_slide = 0.04;        // [1]
  double dump_slide = 0.10;        // [1]
  double recovery_slide = 0.03;    // re-fill once the slide is below this … [1]
  double hold_deceleration = 2.0;  // wheel surface deceleration beyond the reference's that holds [m/s²]
  double dump_deceleration = 4.0;  // … that dumps [m/s²]
  double hold_jerk = 50.0;         // rise of that deceleration that holds early [m/s³]
  double refill_pulse = 0.05;      // each re-fill step applies for this long … [s]
  double refill_hold = 0.15;       // … then holds for this long [s]
  int refill_steps = 6;            // re-fill steps before the full demand is let through
  double max_hold = 1.0;           // a hold this long tries a re-fill [s]
};

template <class V>
void visit(V& v, SlipDecelerationParams& p) {
  constexpr std::string_view src = "estimate; structure after commercial WSP, docs/wsp.md §3.2";
  v.quantity(p.hold_slide, {"hold_slide", Dimension::dimensionless, "Slide that holds the cylinder pressure", src},
             slide_ratio);
  v.quantity(p.dump_slide, {"dump_slide", Dimension::dimensionless, "Slide that dumps", src}, slide_ratio);
  v.check(p.hold_slide <= p.dump_slide, "hold_slide", "hold_slide ≤ dump_slide");
  v.quantity(p.recovery_slide, {"recovery_slide", Dimension::dimensionless, "Slide below which re-filling starts", src},
             slide_ratio);
  v.check(p.recovery_slide <= p.hold_slide, "recovery_slide", "recovery_slide ≤ hold_slide");
  v.quantity(p.hold_deceleration,
             {"hold_deceleration", Dimension::acceleration,
              "Wheel surface deceleration beyond the reference's that holds", src},
             above(0.0, 100.0, "a sliding wheel decelerates at a few m/s²"));
  v.quantity(p.dump_deceleration, {"dump_deceleration", Dimension::acceleration, "… that dumps", src},
             above(0.0, 100.0, "a sliding wheel decelerates at a few m/s²"));
  v.check(p.hold_deceleration <= p.dump_deceleration, "hold_deceleration", "hold_deceleration ≤ dump_deceleration");
  v.quantity(p.hold_jerk,
             {"hold_jerk", Dimension::jerk,
              "Rise of that deceleration per second (m/s³) that holds before the thresholds are reached", src},
             above(0.0, 1e4, "jerk of a wheel starting to slide"));
  v.quantity(p.refill_pulse, {"refill_pulse", Dimension::time, "Each re-fill step applies for this long", src},
             between(0.001, 2.0, "re-fill pulses last tens of ms"));
  v.quantity(p.refill_hold, {"refill_hold", Dimension::time, "… then holds for this long", src},
             between(0.0, 2.0, "re-fill holds last tens to hundreds of ms"));
  v.integer(p.refill_steps,
            {"refill_steps", Dimension::dimensionless, "Re-fill steps before the demand is let through", src}, 0, 100);
  v.quantity(p.max_hold,
             {"max_hold", Dimension::time,
              "A hold this long tries a re-fill (a wheel steady at a held slide is probed for more adhesion)", src},
             between(0.01, 60.0, "holds last tenths of a second to seconds"));
}

struct PeakSeekingParams {
  bool operator==(const PeakSeekingParams&) const = default;
  double initial_slide = 0.04;  // target slide at the start of a slide [1]
  double min_slide = 0.01;      // [1]
  double max_slide = 0.15;      // [1]
  double band = 0.01;           // dead band around the target: hold [1]
  double adapt_rate = 0.2;      // speed at which the target moves [1/s]
  double slope_slide = 0.002;   // change of slide below which no slope is judged [1]
  double probe_interval = 1.0;  // longest continuous hold or dump before one apply sample probes [s]
};

template <class V>
void visit(V& v, PeakSeekingParams& p) {
  constexpr std::string_view src = "estimate; creep-force-slope seeking, docs/wsp.md §3.3";
  v.quantity(p.initial_slide, {"initial_slide", Dimension::dimensionless, "Target slide when seeking starts", src},
             slide_ratio);
  v.quantity(p.min_slide, {"min_slide", Dimension::dimensionless, "Lowest target slide", src}, slide_ratio);
  v.quantity(p.max_slide, {"max_slide", Dimension::dimensionless, "Highest target slide", src}, slide_ratio);
  v.check(p.min_slide <= p.initial_slide && p.initial_slide <= p.max_slide, "initial_slide",
          "min_slide ≤ initial_slide ≤ max_slide");
  v.quantity(p.band, {"band", Dimension::dimensionless, "Dead band about the target in which it holds", src},
             slide_ratio);
  v.quantity(p.adapt_rate,
             {"adapt_rate", Dimension::frequency, "Rate at which the target slide follows the slope's sign", src},
             between(0.0, 100.0, "a target adapts over tenths of a second to seconds"));
  v.quantity(p.slope_slide,
             {"slope_slide", Dimension::dimensionless, "Change of slide below which the slope is not judged", src},
             slide_ratio);
  v.quantity(p.probe_interval,
             {"probe_interval", Dimension::time,
              "Longest continuous hold or dump before one apply sample probes the adhesion (keeps it under the "
              "safety timer)",
              src},
             between(0.01, 60.0, "a probe every tenths of a second to seconds"));
}

}  // namespace labrador
