// studies/optimisation_nsga2.hpp — several objectives: pagmo's NSGA-II.
//
// Deb et al.'s NSGA-II (pagmo2 `nsga2`, its default crossover and mutation
// settings) over the unit cube, seeded by the study's seed. The population
// and each generation's offspring go to `evaluate` as one batch, which runs
// them on the thread pool and records them in order, so the history does not
// depend on the number of threads. Kept in its own file: pagmo's headers
// (Boost serialization) are the slowest to compile of the project.
#pragma once

#include <cstdint>

#include "studies/optimisation.hpp"

namespace labrador::studies {

void nsga2_search(const OptimisationSettings& settings, std::size_t dimension, std::uint64_t seed,
                  const Evaluate& evaluate);

}  // namespace labrador::studies
