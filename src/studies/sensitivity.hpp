// studies/sensitivity.hpp — which inputs matter: one-at-a-time and Morris.
//
// Inputs are scaled to x ∈ [0, 1] (the variable's low to high); the study
// maps x back to a value (study_spec.cpp).
//
// One at a time (the tornado): the base point, then each variable alone at
// low (x = 0) and at high (x = 1) with the others at the base: 2k + 1 runs.
//
// Morris elementary effects (Morris 1991, with Campolongo et al. 2007's μ*):
// r trajectories on a grid of p levels {0, 1/(p−1), …, 1}. A trajectory
// starts at a random grid point and moves one variable at a time, in a
// random order, by Δ = p / (2(p − 1)) — up from the lower half of the levels,
// down from the upper half, so every point stays on the grid: k + 1 runs.
// The elementary effect of variable j is EE_j = (y(x + Δe_j) − y(x)) / Δ per
// trajectory; μ is their mean, μ* the mean of |EE_j| (a variable whose
// effects change sign still ranks high) and σ their standard deviation
// (n − 1; interaction or non-linearity). Cost r(k + 1) runs, and no
// smoothness is assumed: a difference quotient over a finite step is defined
// across the WSP's discontinuous response, which Sobol indices' N(k + 2) runs
// estimate only slowly (docs/studies.md, "Sensitivity").
// Random numbers are those of studies/sampling.hpp, from (seed, trajectory,
// variable) alone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace labrador::studies {

// Points in [0, 1]^k, and for each point after a trajectory's first the
// variable that moved to reach it (`moved[i]` for point i; unused at a start).
struct SensitivityDesign {
  std::vector<std::vector<double>> points;
  std::vector<std::size_t> moved;
  std::size_t trajectory_length = 0;  // points per trajectory: k + 1 (Morris), 2k + 1 (one at a time)
};

// `base[j]` is variable j's base x.
SensitivityDesign one_at_a_time_design(const std::vector<double>& base);

// r trajectories over p levels (p even ≥ 2).
SensitivityDesign morris_design(std::size_t variables, std::size_t trajectories, std::size_t levels,
                                std::uint64_t seed);

struct ElementaryEffects {
  double mu = 0.0;        // mean of EE_j
  double mu_star = 0.0;   // mean of |EE_j|
  double sigma = 0.0;     // standard deviation of EE_j (NaN with fewer than 2)
  std::size_t count = 0;  // effects with both ends finite
};

// Per variable, from y at every point of a Morris design (NaN ends skipped).
std::vector<ElementaryEffects> morris_effects(const SensitivityDesign& d, const std::vector<double>& y);

struct TornadoBar {
  double low = 0.0;                             // y with the variable at low
  double high = 0.0;                            // at high
  [[nodiscard]] double swing() const noexcept;  // |high − low|
};

// Per variable, from y at every point of a one-at-a-time design (y[0]: the base).
std::vector<TornadoBar> tornado(const SensitivityDesign& d, const std::vector<double>& y);

}  // namespace labrador::studies
