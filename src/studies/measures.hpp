// studies/measures.hpp — figures measured from a run for the validation
// suite and the tests, beyond what every run's summary holds
// (simulation/summary.hpp).
#pragma once

#include <vector>

#include "simulation/model.hpp"
#include "simulation/run.hpp"

namespace labrador::studies {

// Paper Fig. 7: the increments of incoming adhesion on wheelsets
// first_sanded, first_sanded + 1, … (0-based, `count` of them) over the base
// μ0, where the first of them was laying sand. Needs a recording at every step.
std::vector<double> sand_increments(const Model& m, const RunResult& r, std::size_t first_sanded, std::size_t count);

}  // namespace labrador::studies
