// io/progress_line.hpp — the progress line `labrador run` shows on a terminal.
//
// Simulated time, speed, position, the fraction done and the wall time left.
// The time left is the wall time so far scaled by the simulated time still
// expected (simulation/progress.hpp: the time to standstill at the mean
// deceleration so far, capped by the run's limits) over the simulated time
// done, so it assumes that each simulated second costs the same.
#pragma once

#include <cstddef>
#include <string>

#include "simulation/progress.hpp"

namespace labrador::io {

// One line without a line break, e.g.
// "  t = 41.2 s  v = 12.3 m/s  x = 1034 m  62 %  about 3 s left".
[[nodiscard]] std::string progress_line(const RunProgress& p, double wall_elapsed);

// The line of a study or batch, e.g. "  [120/400] runs  30 %  12.3 s  about 29 s left":
// the time left is the wall time so far per run finished (`started_with`
// were finished before, by an earlier run of a resumed study).
[[nodiscard]] std::string batch_progress_line(std::size_t finished, std::size_t total, std::size_t started_with,
                                              double wall_elapsed);

}  // namespace labrador::io
