// studies/measures.hpp — figures measured from a run, shared by the
// validation suite and the tests.
#pragma once

#include <vector>

#include "simulation/model.hpp"
#include "simulation/run.hpp"

namespace labrador::studies {

// Adhesion utilisation over a recorded run (UIC 541-05 sense, strict form):
// Σ wheel–rail force against Σ of the Polach curve's peak at the speed of each
// sample (what the rail could give), over samples above `min_speed`; drag is
// not counted. The incoming adhesion of each wheelset (with any sand) is what
// the rail could give it. Needs the run's recording.
double adhesion_utilisation(const Model& m, const RunResult& r, double min_speed = 2.0);

// Paper Fig. 7: the increments of incoming adhesion on wheelsets
// first_sanded, first_sanded + 1, … (0-based, `count` of them) over the base
// μ0, where the first of them was laying sand. Needs a recording at every step.
std::vector<double> sand_increments(const Model& m, const RunResult& r, std::size_t first_sanded, std::size_t count);

// Largest relative residual of the energy balance over the run.
double energy_residual(const Model& m, const RunResult& r) noexcept;

}  // namespace labrador::studies
