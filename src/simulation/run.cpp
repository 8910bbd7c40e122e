#include "simulation/run.hpp"

#include "simulation/simulation.hpp"

namespace labrador {

RunResult run(const Model& m, const RunOptions& options) {
  Simulation sim(m, options);
  while (sim.step()) {}
  return std::move(sim).result();
}

const char* end_reason_name(EndReason r) noexcept {
  switch (r) {
    case EndReason::standstill:
      return "standstill";
    case EndReason::time_limit:
      return "time_limit";
    case EndReason::distance_limit:
      return "distance_limit";
    case EndReason::non_finite:
      return "non_finite";
    case EndReason::cancelled:
      return "cancelled";
  }
  return "unknown";
}

}  // namespace labrador
