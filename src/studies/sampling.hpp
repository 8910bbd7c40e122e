// studies/sampling.hpp — random inputs of a Monte Carlo study, reproducibly.
//
// Every random number is a function of (seed, run, variable) alone — a
// splitmix64 hash of the three, never a generator shared between runs — so a
// study gives bit-identical samples whatever the number of threads or the
// order runs finish in. Each distribution is sampled by its inverse CDF from
// one uniform u in (0, 1), which is what lets Latin hypercube sampling
// stratify u: with `latin_hypercube`, run i of N of variable j takes
// u = (π_j(i) + v)/N, π_j a permutation drawn from (seed, j) and v the run's
// own uniform.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace labrador::studies {

enum class DistributionKind { uniform, normal, lognormal, triangular, choice };

struct Distribution {
  DistributionKind kind = DistributionKind::uniform;
  double a = 0.0;               // uniform: low; normal: mean; lognormal: median; triangular: low
  double b = 1.0;               // uniform: high; normal: standard deviation; lognormal: σ of ln x; triangular: mode
  double c = 0.0;               // triangular: high
  std::vector<double> weights;  // choice: one per value (need not sum to 1)
  double min = -1e300;          // every draw is clipped to [min, max]
  double max = 1e300;
};

// A uniform number in (0, 1), from (seed, run, variable) alone.
double uniform01(std::uint64_t seed, std::uint64_t run, std::uint64_t variable) noexcept;

// The value of `d` at cumulative probability u (for choice: the index chosen).
double inverse_cdf(const Distribution& d, double u);

// Φ⁻¹(u), the standard normal quantile (Acklam's rational approximation, one
// Newton step on erfc: relative error < 1e-15).
double normal_quantile(double u);

// u of every run of one variable: independent, or Latin hypercube strata.
std::vector<double> uniforms(std::uint64_t seed, std::uint64_t variable, std::size_t runs, bool latin_hypercube);

// The N draws of `d` for variable `variable`, clipped to [min, max].
std::vector<double> sample(const Distribution& d, std::uint64_t seed, std::uint64_t variable, std::size_t runs,
                           bool latin_hypercube);

}  // namespace labrador::studies
