// simulation/resource_limits.hpp — what a scenario may make labrador allocate
// and compute.
//
// Every size of a run follows from its scenario: the adhesion map from the
// distance limit and the map resolution (§2.1 items 4–5), the friction brakes'
// dead-time delay lines from the dead time and the time step (§2.7), the time
// series from the time limit, the output interval and the outputs chosen, and
// the work from the time limit, the time step and the number of wheelsets.
// compile() estimates each for the worst case (a run that goes on to its time
// and distance limits) and refuses a scenario above a limit, naming the key
// to change and the estimate, so that no scenario can exhaust memory or hold
// a machine for hours. The limits are far above any scenario of the library
// (docs/bounds.md gives each with its reason).
#pragma once

#include <string>
#include <vector>

#include "simulation/model.hpp"

namespace labrador {

// The adhesion map: 16 B a cell, 2 cells a metre at the default 0.5 m.
inline constexpr double max_adhesion_map_bytes = 256e6;
// The dead-time delay lines: 8 B per wheelset per step of dead time.
inline constexpr double max_delay_line_bytes = 64e6;
// The recorded time series, one double per column per sample.
inline constexpr double max_recording_bytes = 1e9;
// Wheelset-steps of a run (steps × wheelsets): 1e9 is ~15 min at ~1 µs each;
// the default scenario needs at most 1e6, the 12-car benchmark 6e6.
inline constexpr double max_wheelset_steps = 1e9;
// A problem naming the key and the estimate for each limit above that a
// compiled model would exceed.
std::vector<ScenarioProblem> resource_limit_problems(const Model& m);

// The work of a run that goes on to its time limit: steps × wheelsets.
double worst_case_wheelset_steps(const Model& m);

// Sizes as the limits' messages give them: "3.2 GB", "640.0 MB", "12.0 kB";
// a whole count in full ("600000000"), easier to check than 6e+08.
std::string bytes_text(double bytes);
std::string count_text(double n);

}  // namespace labrador
