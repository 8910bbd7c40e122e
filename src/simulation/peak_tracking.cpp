#include "simulation/peak_tracking.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace labrador {
namespace {

// The bands about the last full search within which its peak is followed.
constexpr double mu0_band = 0.05;
constexpr double load_band = 0.05;
constexpr double speed_band = 0.10;
// How far below the peak another maximum must be for the peak to be followed.
constexpr double rival_margin = 0.20;
// A peak is accepted once F's quadratic correction is below this share of F.
constexpr double correction_tolerance = 1e-10;
// Force evaluations before the search gives up and searches the whole curve.
constexpr int max_evaluations = 4;
// The step that measures the curvature when none is known, and the farthest a
// Newton step may go, relative to s.
constexpr double probe_step = 1e-4;
constexpr double max_step = 0.05;

bool within(double x, double centre, double band) noexcept { return std::fabs(x - centre) <= band * centre; }

bool same_shape(const AdhesionCondition& a, const AdhesionCondition& b) noexcept {
  return a.A == b.A && a.B == b.B && a.kA == b.kA && a.kS == b.kS;
}

// Whether `track` may follow its peak into condition `c` at `load` and `speed`.
bool followable(const PeakTrack& track, const AdhesionCondition& c, double load, double speed) noexcept {
  return track.creepage > 0.0 && same_shape(track.searched, c) && within(c.mu0, track.searched.mu0, mu0_band) &&
         within(load, track.searched_load, load_band) && within(speed, track.searched_speed, speed_band);
}

double full_search(const AdhesionCondition& c, const ContactGeometry& g, double shear_modulus, double load,
                   double speed, PeakTrack& track) noexcept {
  const PeakCreepForce peak = polach_peak_force(c, g, shear_modulus, load, speed);
  // Only an interior maximum well above any other is followed: one at s = 1
  // (or no load), or with a rival that the bands could let overtake it, is
  // searched again at the next sample.
  const bool followed = peak.force > 0.0 && peak.creepage < 1.0 && peak.rival <= (1.0 - rival_margin) * peak.force;
  track = {c, load, speed, followed ? peak.creepage : 0.0, 0.0, 0.0};
  return peak.force;
}

// The peak followed by `track`, or found by the full search where it cannot be.
double followed_peak_force(const AdhesionCondition& c, const ContactGeometry& g, double shear_modulus,
                           double normal_load, double reference_speed, PeakTrack& track) noexcept {
  if (!followable(track, c, normal_load, reference_speed))
    return full_search(c, g, shear_modulus, normal_load, reference_speed, track);
  const PolachTerms<double> terms = polach_terms(c, polach_scale(g, shear_modulus, normal_load));
  const auto at = [&](double s) { return polach_creep_force(terms, s, reference_speed, PolachKernel::fast); };
  // Start where the peak would be had it drifted as it did over the last sample.
  double s = track.creepage * (1.0 + track.drift);
  CreepForce f = at(s);
  double curvature = track.curvature;
  for (int evaluation = 1;; ++evaluation) {
    double step = 0.0;
    if (curvature < 0.0) {
      // Newton on ∂F/∂s; F's quadratic model gives the peak.
      step = -f.dforce_dcreepage / curvature;
      const double correction = 0.5 * f.dforce_dcreepage * step;  // ½·F'·Δs = −F'²/(2F'') ≥ 0
      const double peak = s + step;
      // A peak that moved past s = 1 is the end point's: the full search finds it.
      if (correction <= correction_tolerance * f.force && std::fabs(step) <= max_step * s && peak < 1.0) {
        track.drift = peak / track.creepage - 1.0;
        track.creepage = peak;
        track.curvature = curvature;
        return f.force + correction;
      }
    } else {
      step = std::copysign(probe_step * s, f.dforce_dcreepage);
    }
    const double next = s + step;
    if (evaluation == max_evaluations || !(std::fabs(step) <= max_step * s) || !(next > 1e-6 && next < 1.0)) break;
    const CreepForce f_next = at(next);
    curvature = (f_next.dforce_dcreepage - f.dforce_dcreepage) / (next - s);
    if (!(curvature < 0.0)) break;
    s = next;
    f = f_next;
  }
  return full_search(c, g, shear_modulus, normal_load, reference_speed, track);
}

}  // namespace

double tracked_peak_force(const AdhesionCondition& c, const ContactGeometry& g, double shear_modulus,
                          double normal_load, double reference_speed, PeakTracks& tracks) noexcept {
  std::array<PeakTrack, 2>& recent = tracks.recent;
  std::size_t k = 0;
  while (k + 1 < recent.size() && !followable(recent[k], c, normal_load, reference_speed)) ++k;
  // The one followed, or else the least recent (searched afresh), goes first;
  // one taken up again drifted over samples it did not see.
  if (k > 0 && followable(recent[k], c, normal_load, reference_speed)) recent[k].drift = 0.0;
  std::rotate(recent.begin(), recent.begin() + static_cast<std::ptrdiff_t>(k),
              recent.begin() + static_cast<std::ptrdiff_t>(k) + 1);
  return followed_peak_force(c, g, shear_modulus, normal_load, reference_speed, recent.front());
}

}  // namespace labrador
