#include "wheelset/wsp.hpp"

#include <cmath>

namespace labrador {
namespace {

// Time for which `condition` has held, reset as soon as it fails.
double held_for(bool condition, double held, double period) noexcept { return condition ? held + period : 0.0; }

// A millionth of a sample: absorbs the round-off of times summed sample by
// sample (30 × 0.01 s sums to 0.30000000000000010 s), so that a threshold of
// a whole number of samples is passed one sample after it is reached.
constexpr double round_off = 1e-6;

// Whether a time summed sample by sample is longer than `limit`.
bool longer_than(double held, double limit, double period) noexcept { return held > limit + round_off * period; }

// §3.6: the two-state controller.
void paper_controller_update(const WspParams& p, double slide, double wheel_acceleration, double period,
                             WspState& s) noexcept {
  if (!s.releasing) {
    s.above_release = held_for(slide > p.release_slide, s.above_release, period);
    if (p.enabled && longer_than(s.above_release, p.release_time, period)) {
      s.releasing = true;
      s.reapply_pending = false;
      s.below_reapply = 0.0;
      ++s.releases;
    }
  } else {
    if (!s.reapply_pending) {
      // A reference from the wheels needs the wheel spun up; the true speed or a radar shows re-adhesion by the slide.
      const bool from_wheels = p.reference == WspReference::estimated || p.reference == WspReference::train;
      const bool spun_up = !from_wheels || wheel_acceleration < p.recovery_acceleration;
      const bool recovered = slide < p.reapply_slide && spun_up;
      s.below_reapply = held_for(recovered, s.below_reapply, period);
      if (longer_than(s.below_reapply, p.reapply_time, period)) {
        s.reapply_pending = true;
        s.reapply_timer = 0.0;
      }
    } else {
      s.reapply_timer += period;
    }
    // Re-apply `reapply_delay` after the decision: at once when it is 0.
    if (s.reapply_pending && s.reapply_timer >= p.reapply_delay - round_off * period) {
      s.releasing = false;
      s.reapply_pending = false;
      s.above_release = 0.0;
      ++s.reapplications;
    }
  }
}

// §3.7 sanding request and §2.6 dynamic-brake isolation, for every controller.
void slide_monitor_update(const WspParams& p, double slide, double period, WspState& s) noexcept {
  // §3.7: sanding request — on after a sustained slide, off as soon as the
  // creepage has fallen below the stop threshold.
  if (!s.sanding_request) {
    s.above_sand = held_for(slide > p.sand_trigger_slide, s.above_sand, period);
    s.sanding_request = longer_than(s.above_sand, p.sand_trigger_time, period);
  } else if (slide < p.sand_stop_slide) {
    s.sanding_request = false;
    s.above_sand = 0.0;
  }

  // §2.6: excessive slide isolates the dynamic brake until the train stops.
  s.above_isolation = held_for(slide > p.isolation_slide, s.above_isolation, period);
  if (longer_than(s.above_isolation, p.isolation_time, period)) s.dynamic_brake_isolated = true;
}

// The phases of the slip_deceleration controller.
enum SlipDecelerationPhase : int { apply_phase = 0, hold_phase, dump_phase, refill_phase };

// docs/wsp.md §3.2: thresholds on slide, excess deceleration and its rise
// (jerk) hold, then dump; a dump ends in a hold once the wheel spins up; a
// recovered wheel, or one held for `max_hold`, is re-filled in steps (apply
// pulse, hold) before the full demand is let through.
WspValve slip_deceleration_update(const SlipDecelerationParams& p, const WspSample& x, double period,
                                  WspState& s) noexcept {
  const double jerk = (x.excess_deceleration - s.previous_deceleration) / period;
  s.previous_deceleration = x.excess_deceleration;
  const bool dump = x.slide > p.dump_slide || x.excess_deceleration > p.dump_deceleration;
  const bool hold = x.slide > p.hold_slide || x.excess_deceleration > p.hold_deceleration || jerk > p.hold_jerk;
  const auto enter = [&s](int phase) {
    s.phase = phase;
    s.phase_time = 0.0;
  };
  s.phase_time += period;
  switch (s.phase) {
    case apply_phase:
      if (dump) {
        enter(dump_phase);
      } else if (hold) {
        enter(hold_phase);
      }
      break;
    case hold_phase:
      if (dump) {
        enter(dump_phase);
      } else if ((x.slide < p.recovery_slide && x.wheel_acceleration <= 0.0) || s.phase_time > p.max_hold) {
        enter(refill_phase);
        s.refill_step = 0;
      }
      break;
    case dump_phase:
      // The wheel has turned back towards the train speed: hold there.
      if (x.wheel_acceleration > 0.0 || x.slide < p.recovery_slide) enter(hold_phase);
      break;
    default:  // refill_phase
      if (dump) {
        enter(dump_phase);
      } else if (hold) {
        enter(hold_phase);
      } else if (s.phase_time > p.refill_pulse + p.refill_hold) {
        s.phase_time = 0.0;
        if (++s.refill_step >= p.refill_steps) enter(apply_phase);
      }
      break;
  }
  switch (s.phase) {
    case apply_phase:
      return WspValve::apply;
    case hold_phase:
      return WspValve::hold;
    case dump_phase:
      return WspValve::dump;
    default:
      return s.phase_time <= p.refill_pulse ? WspValve::apply : WspValve::hold;
  }
}

// docs/wsp.md §3.3: the target slide climbs while the estimated adhesion
// force rises with slide (below the peak) and falls back once it drops
// (past it); the valves keep the slide in a band about the target.
WspValve peak_seeking_update(const PeakSeekingParams& p, const WspSample& x, double period, WspState& s) noexcept {
  if (s.target_slide == 0.0) s.target_slide = p.initial_slide;
  const double ds = x.slide - s.previous_slide;
  if (std::abs(ds) > p.slope_slide && x.slide > p.min_slide) {
    const double slope_sign = (x.adhesion_force - s.previous_force) * ds > 0.0 ? 1.0 : -1.0;
    s.target_slide = std::clamp(s.target_slide + slope_sign * p.adapt_rate * period, p.min_slide, p.max_slide);
    s.previous_slide = x.slide;
    s.previous_force = x.adhesion_force;
  } else if (x.slide <= p.min_slide) {
    s.previous_slide = x.slide;
    s.previous_force = x.adhesion_force;
  }
  WspValve command = WspValve::hold;
  if (x.slide > s.target_slide + p.band) command = WspValve::dump;
  if (x.slide < s.target_slide - p.band) command = WspValve::apply;
  // A perturbation: after a long hold or dump, one sample applies.
  s.phase_time = command == WspValve::apply ? 0.0 : s.phase_time + period;
  if (longer_than(s.phase_time, p.probe_interval, period)) {
    s.phase_time = 0.0;
    command = WspValve::apply;
  }
  return command;
}

// docs/wsp.md §2: EN 15595 §5.1.4, a hold or dump longer than the safety
// timer re-applies the brake and inhibits the channel's WSP until the stop; a
// dump longer than dynamic_isolation_time isolates the dynamic brake;
// §5.1.7, an alarm when the slowest wheel has all but stopped turning.
void fitted_monitor_update(const WspValveParams& p, const WspSample& x, double period, WspState& s) noexcept {
  if (s.safety_tripped) s.command = WspValve::apply;
  s.release_held = held_for(s.command != WspValve::apply, s.release_held, period);
  s.longest_release = std::max(s.longest_release, s.release_held);
  if (longer_than(s.release_held, p.safety_timer, period)) {
    s.safety_tripped = true;
    ++s.safety_trips;
    s.command = WspValve::apply;
    s.release_held = 0.0;
  }
  // A vented cylinder and a wheel still sliding: the dynamic brake holds it there.
  s.dump_held = held_for(s.command == WspValve::dump, s.dump_held, period);
  if (longer_than(s.dump_held, p.dynamic_isolation_time, period)) s.dynamic_brake_isolated = true;
  const bool stopped_turning = x.reference_speed > 0.0 && 1.0 - x.slide < p.rotation_fraction;
  s.not_rotating = held_for(stopped_turning, s.not_rotating, period);
  const bool alarm = longer_than(s.not_rotating, p.rotation_time, period);
  if (alarm && !s.rotation_alarm) ++s.rotation_alarms;
  s.rotation_alarm = alarm;
}

}  // namespace

void wsp_update(const WspParams& p, double slide, double wheel_acceleration, double period, WspState& s) noexcept {
  paper_controller_update(p, slide, wheel_acceleration, period, s);
  slide_monitor_update(p, slide, period, s);
}

void wsp_channel_update(const WspParams& p, const WspSample& x, double period, WspState& s) noexcept {
  const WspValve before = s.command;
  switch (p.controller) {
    case WspController::paper:
      paper_controller_update(p, x.slide, x.wheel_acceleration, period, s);
      s.command = s.releasing ? WspValve::dump : WspValve::apply;
      break;
    case WspController::slip_deceleration:
      s.command = p.enabled ? slip_deceleration_update(p.slip_deceleration, x, period, s) : WspValve::apply;
      break;
    case WspController::peak_seeking:
      s.command = p.enabled ? peak_seeking_update(p.peak_seeking, x, period, s) : WspValve::apply;
      break;
    case WspController::plugin:
      s.command = p.enabled ? x.plugin_command : WspValve::apply;
      break;
  }
  if (p.valves.enabled) fitted_monitor_update(p.valves, x, period, s);
  if (s.command == WspValve::dump) s.dump_time += period;
  if (p.controller != WspController::paper) {
    // The paper's controller counts its own cycles.
    if (before == WspValve::apply && s.command != WspValve::apply) ++s.releases;
    if (before != WspValve::apply && s.command == WspValve::apply) ++s.reapplications;
    s.releasing = s.command != WspValve::apply;
  }
  slide_monitor_update(p, x.slide, period, s);
}

}  // namespace labrador
