#include "server/run_budget.hpp"

#include <cmath>

#include <fmt/format.h>

#include "io/input_error.hpp"

namespace labrador::server {
namespace {

[[noreturn]] void refuse(const char* key, std::string problem, std::string expected) {
  io::InputProblem p;
  p.file = "request scenario";
  p.key = key;
  p.problem = std::move(problem);
  p.expected = std::move(expected);
  throw io::InputError({p});
}

}  // namespace

void check_run_budget(const Model& m, const RunBudget& budget) {
  const double steps = std::ceil(m.time_limit / m.time_step);
  const double work = steps * static_cast<double>(m.wheelsets.size());
  if (work > budget.max_wheelset_steps) {
    refuse("simulation.time_limit",
           fmt::format("this run could take {:.0f} wheelset-steps ({:.0f} steps × {} wheelsets), more than the "
                       "server's budget of {:.0f}",
                       work, steps, m.wheelsets.size(), budget.max_wheelset_steps),
           "a shorter time_limit, a longer time_step, or `labrador run` for a run this long");
  }
  const double samples = std::floor(m.time_limit / m.output_interval) + 1.0;
  const double bytes = samples * static_cast<double>(m.outputs.size() + 1) * sizeof(double);
  if (bytes > budget.max_recording_bytes) {
    refuse("simulation.output_interval",
           fmt::format("this run could record {:.1f} MB of time series ({:.0f} samples × {} columns), more than the "
                       "server's budget of {:.1f} MB",
                       bytes / 1e6, samples, m.outputs.size() + 1, budget.max_recording_bytes / 1e6),
           "a longer output_interval, a shorter time_limit or fewer simulation.outputs");
  }
}

}  // namespace labrador::server
