// simulation/peak_tracking.hpp — the Polach curve's peak followed from one
// time-series sample to the next, for the adhesion utilisation.
//
// polach_peak_force (wheelset/contact_patch.hpp) searches the whole curve,
// about 17 force evaluations. Between two samples of one wheelset the
// condition moves little (speed by a fraction of a per cent, μ0 and load
// mostly not at all), so its peak moves little: starting from where the last
// sample's peak was, drifted as it drifted, a Newton step on ∂F/∂s with the
// last curvature finds it in one or two evaluations. The peak force is
// then F + (∂F/∂s)²/(2|∂²F/∂s²|), accepted only once that correction is below
// 1e-10 of F — so that even a curvature wrong by a factor of two leaves the
// peak within 1e-10 relative of the full search's.
//
// Tracking a local maximum cannot see another one overtake it. So the full
// search is run again whenever the condition has left bands about the one of
// the last full search (μ0 and wheel load ±5 %, speed ±10 %, the Polach shape
// A, B, kA, kS exactly), and at every sample while that search's peak was not
// an interior maximum at least 20 % above any other maximum it found (the
// curve still rising at s = 1, or two peaks). Over 2,400 curves (μ0 0.03–0.4,
// A 0.05–0.9, B 0.01–1 s/m, kA 0.3–1, kS 0.05–0.6, speed 45 → 2 m/s, μ0 and
// load wandering by ±30 % and ±20 %) a margin of 5 % was enough and 2 % was
// not; tests/simulation/utilisation_test.cpp checks every shipped scenario,
// and two peaks changing places, against the full search.
#pragma once

#include <array>

#include "environment/adhesion_condition.hpp"
#include "wheelset/contact_patch.hpp"

namespace labrador {

// One wheelset's peak from sample to sample. Value-initialised: no peak yet.
struct PeakTrack {
  AdhesionCondition searched{};  // the condition of the last full search
  double searched_load = 0.0;    // its wheel load [N]
  double searched_speed = 0.0;   // its reference speed [m/s]
  double creepage = 0.0;         // the last peak's creepage; 0: none to follow
  double drift = 0.0;            // its move since the sample before [1]
  double curvature = 0.0;        // ∂²F/∂s² there [N]; 0: not known
};

// A wheelset's tracks, the most recently used first: its μ0 often steps
// between two values (sand laid under it or not), each followed from a full
// search of its own.
struct PeakTracks {
  std::array<PeakTrack, 2> recent{};
};

// How the peak is found: `tracked` as above, `full` the whole search every time.
enum class PeakSearch : unsigned char { tracked, full };

// The peak of the curve of `c` for a contact of geometry `g`, shear modulus G
// [Pa] and normal load Q [N] at reference speed V [m/s], as polach_peak_force
// gives it to 1e-9 relative; `tracks` are the wheelset's, updated.
[[nodiscard]] double tracked_peak_force(const AdhesionCondition& c, const ContactGeometry& g, double shear_modulus,
                                        double normal_load, double reference_speed, PeakTracks& tracks) noexcept;

}  // namespace labrador
