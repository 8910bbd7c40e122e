// The adhesion utilisation with the Polach peak followed from sample to
// sample (simulation/peak_tracking.hpp) against the full search at every
// sample: within 1e-9 relative on every shipped scenario, and peak by peak
// where the condition moves slowly, jumps, or has its highest point at s = 1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "io/scenario_library.hpp"
#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"
#include "simulation/utilisation.hpp"

namespace labrador {
namespace {

constexpr double tolerance = 1e-9;

TEST(Utilisation, FollowedPeaksGiveTheFullSearchsUtilisationOnEveryScenario) {
  int scenarios = 0;
  std::printf("%-44s %12s %10s\n", "scenario", "utilisation", "error");
  for (const io::LibraryEntry& e : io::library_entries()) {
    if (e.kind == io::LibraryKind::preset || e.kind == io::LibraryKind::study) continue;
    SCOPED_TRACE(e.name);
    const Model m =
        io::load_scenario_file(std::filesystem::path(LABRADOR_SOURCE_DIR) / "scenarios" / std::string(e.path)).model;
    const RunResult r = run(m);
    ASSERT_TRUE(r.recording);
    const std::optional<double> full = adhesion_utilisation(m, *r.recording, 2.0, PeakSearch::full);
    const std::optional<double> tracked = adhesion_utilisation(m, *r.recording, 2.0, PeakSearch::tracked);
    ASSERT_EQ(full.has_value(), tracked.has_value());
    if (!full) continue;
    const double error = std::fabs(*tracked - *full) / *full;
    std::printf("%-44s %12.9f %10.2e\n", e.name.c_str(), *full, error);
    EXPECT_LE(error, tolerance);
    ++scenarios;
  }
  EXPECT_GE(scenarios, 20);
}

// Wet rail (the benchmark stops' μ0) on a 2-car's contact.
const ContactGeometry geometry{5.8e-3, 4.9e-3, 3.9};
constexpr double shear_modulus = 8.0e10;

void expect_full_searchs_peak(const AdhesionCondition& c, double load, double speed, PeakTracks& tracks) {
  const double full = polach_peak_force(c, geometry, shear_modulus, load, speed).force;
  const double tracked = tracked_peak_force(c, geometry, shear_modulus, load, speed, tracks);
  EXPECT_NEAR(tracked, full, tolerance * full) << "μ0 " << c.mu0 << ", load " << load << " N, " << speed << " m/s";
}

TEST(Utilisation, AFollowedPeakIsTheFullSearchsAsTheSpeedFalls) {
  const AdhesionCondition wet{0.05, 0.4, 0.6, 1.0, 0.4};
  PeakTracks tracks;
  for (double v = 45.0; v > 2.0; v -= 0.04) expect_full_searchs_peak(wet, 60e3, v, tracks);
  EXPECT_GT(tracks.recent[0].creepage, 0.0);  // followed to the end
  EXPECT_LT(tracks.recent[0].curvature, 0.0);
}

TEST(Utilisation, AFollowedPeakIsTheFullSearchsWhenTheConditionMoves) {
  PeakTracks tracks;
  AdhesionCondition c{0.05, 0.4, 0.6, 1.0, 0.4};
  for (int k = 0; k < 400; ++k) {
    // μ0 and load wander within the bands, μ0 steps between two values (sand
    // laid and not) and now and then jumps out of both; the shape changes half-way.
    c.mu0 = 0.05 * (1.0 + 0.015 * std::sin(0.3 * k)) * (k % 97 == 0 ? 2.0 : 1.0) * (k % 7 < 3 ? 1.5 : 1.0);
    if (k == 200) c = {0.09, 0.2, 0.3, 0.6, 0.2};
    const double load = 60e3 * (1.0 + 0.03 * std::sin(0.11 * k));
    expect_full_searchs_peak(c, load, 40.0 - 0.09 * k, tracks);
  }
}

TEST(Utilisation, TheHigherOfTwoPeaksIsTheFullSearchsWhereTheyChangePlaces) {
  // μ falls to a tenth of μ0 (A = 0.1) and the atan of eq. (9) rises slowly
  // (kS = 0.05): a peak at s ≈ 0.0035 and another at s ≈ 0.057, which
  // overtakes it near 23.8 m/s. Followed, the first would be 3.5 % short.
  const AdhesionCondition two_peaks{0.4, 0.1, 0.6, 1.0, 0.05};
  PeakTracks tracks;
  for (double v = 45.0; v > 2.0; v -= 0.05) expect_full_searchs_peak(two_peaks, 60e3, v, tracks);
}

TEST(Utilisation, APeakAtTheEndOfTheCurveIsSearchedEveryTime) {
  // A curve still rising at s = 1 (μ hardly falls at walking pace, kS < kA):
  // its maximum is the end point, which is not followed.
  const AdhesionCondition rising{0.1, 0.9, 0.01, 1.0, 0.1};
  PeakTracks tracks;
  for (double v = 3.0; v > 2.0; v -= 0.05) {
    expect_full_searchs_peak(rising, 60e3, v, tracks);
    EXPECT_EQ(tracks.recent[0].creepage, 0.0);
  }
}

}  // namespace
}  // namespace labrador
