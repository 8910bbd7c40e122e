// studies/study_statistics.hpp — what many runs amount to.
//
// Sample statistics of one measure over a study's runs, and the estimate of
// a probability from a count of runs (the overrun risk of a Monte Carlo
// study). Non-finite values (a measure a run does not have) are left out.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace labrador::studies {

struct MeasureStatistics {
  std::size_t count = 0;  // finite values
  double mean = 0.0;
  double standard_deviation = 0.0;  // with n − 1 (0 for one value)
  double p5 = 0.0, p50 = 0.0, p95 = 0.0, p99 = 0.0;
};

// The p-quantile (p in [0, 1]) of sorted values by linear interpolation
// between order statistics (Hyndman & Fan type 7, as numpy and R default).
double percentile(std::span<const double> sorted, double p);

// NaN fields when no value is finite.
MeasureStatistics measure_statistics(std::span<const double> values);

struct Proportion {
  std::size_t trials = 0;
  std::size_t successes = 0;
  double estimate = 0.0;  // successes / trials
  double lower = 0.0;     // Wilson score interval at 95 % (z = 1.96)
  double upper = 0.0;
};

// The Wilson score interval: unlike the normal approximation it stays in
// [0, 1] and does not collapse to zero width when no run (or every run)
// overruns, which is the usual case for a rare overrun at small N.
Proportion wilson_interval(std::size_t successes, std::size_t trials, double z = 1.959963984540054);

// The estimate after the first 10, 20, 50, 100, 200, 500, 1000, … runs of
// `exceeds` and after all of them: how it converges as N grows.
std::vector<Proportion> convergence(const std::vector<bool>& exceeds);

}  // namespace labrador::studies
