#include "wheelset/wsp.hpp"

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

}  // namespace

void wsp_update(const WspParams& p, double slide, double wheel_acceleration, double period, WspState& s) noexcept {
  // §3.6: the two-state controller.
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
      const bool spun_up = p.reference == WspReference::true_speed || wheel_acceleration < p.recovery_acceleration;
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

}  // namespace labrador
