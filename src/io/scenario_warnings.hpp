// io/scenario_warnings.hpp — values a scenario may have but rarely means.
//
// A warning never changes a result: the value is used as given. `run` and
// `check` print each to stderr ("file:line:col: warning: …") and summary.json
// lists them (RunSummary::warnings). Each has a physical reason
// (docs/bounds.md, "Warnings"):
//   - environment.initial_speed as a bare number (m/s) above the train's top
//     speed: "75" meant as 75 mph runs at 168 mph;
//   - a brake demand above the brake controller's emergency rate, the most a
//     train's brakes are designed to give (paper §3.5);
//   - an adhesion μ0 above the built-in dry rail's (Polach's recommendation,
//     docs/sources.md §2.2), the top of what dry rail shows;
//   - a time step longer than the shortest timer of an enabled WSP (§2.7):
//     the controller can act only once a step, so the timer is not resolved.
#pragma once

#include <vector>

#include "io/document.hpp"
#include "io/input_error.hpp"
#include "simulation/scenario.hpp"

namespace labrador::io {

// The warnings of the valid scenario `sc` read from the document `root`,
// located at the keys of `root` that set the values.
std::vector<InputProblem> scenario_warnings(const Node& root, const Scenario& sc);

// Top speed used by the bare-speed warning: the highest dynamic-brake S_top
// of the train's vehicles with one enabled, else 125 mph (55.9 m/s), the
// highest line speed of the British main lines the LABRADOR model was made for.
double train_top_speed(const TrainParams& train);

}  // namespace labrador::io
