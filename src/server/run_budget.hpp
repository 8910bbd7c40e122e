// server/run_budget.hpp — what one run of the workbench may cost.
//
// compile() already refuses a scenario past labrador's hard limits
// (simulation/resource_limits.hpp: ~15 min of computing, 1 GB of time
// series). A server shares one machine between every request, so it refuses
// a run well below those: one that could compute for minutes, or record more
// than it can keep. Both estimates are for the worst case, a run that goes
// on to simulation.time_limit, as compile()'s are.
#pragma once

#include <cstddef>

#include "simulation/model.hpp"

namespace labrador::server {

struct RunBudget {
  // Wheelset-steps (steps × wheelsets): 2e8 is a few minutes of one core.
  double max_wheelset_steps = 2e8;
  // Bytes of recorded time series.
  double max_recording_bytes = 256e6;
};

// Throws io::InputError naming the key to change and the estimate.
void check_run_budget(const Model& m, const RunBudget& budget);

}  // namespace labrador::server
