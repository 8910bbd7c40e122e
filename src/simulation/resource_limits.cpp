#include "simulation/resource_limits.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace labrador {

std::string bytes_text(double bytes) {
  std::ostringstream s;
  s << std::fixed;
  s.precision(1);
  if (bytes >= 1e9) {
    s << bytes / 1e9 << " GB";
  } else if (bytes >= 1e6) {
    s << bytes / 1e6 << " MB";
  } else {
    s << bytes / 1e3 << " kB";
  }
  return s.str();
}

std::string count_text(double n) {
  std::ostringstream s;
  s << std::fixed;
  s.precision(0);
  s << n;
  return s.str();
}

double worst_case_wheelset_steps(const Model& m) {
  return std::ceil(m.time_limit / m.time_step) * static_cast<double>(m.wheelsets.size());
}

std::vector<ScenarioProblem> resource_limit_problems(const Model& m) {
  std::vector<ScenarioProblem> found;
  const double map_bytes = static_cast<double>(m.map_cells) * sizeof(RailConditioning);
  if (map_bytes > max_adhesion_map_bytes) {
    found.push_back({"environment.conditioning.resolution",
                     "an adhesion map of at most " + bytes_text(max_adhesion_map_bytes) + "; this one would need " +
                         bytes_text(map_bytes) + " (" + count_text(static_cast<double>(m.map_cells)) +
                         " cells) — use a coarser resolution or a shorter simulation.distance_limit",
                     ""});
  }
  const double delay_bytes = static_cast<double>(m.delay_line_size) * sizeof(double);
  if (delay_bytes > max_delay_line_bytes) {
    found.push_back({"simulation.time_step",
                     "dead-time delay lines of at most " + bytes_text(max_delay_line_bytes) + "; these would need " +
                         bytes_text(delay_bytes) + " (" + count_text(static_cast<double>(m.delay_line_size)) +
                         " steps of dead time over the train) — use a longer time_step or shorter dead times",
                     ""});
  }
  const double steps = std::ceil(m.time_limit / m.time_step);
  const double samples = std::floor(m.time_limit / m.output_interval) + 1.0;
  const double columns = static_cast<double>(m.outputs.size() + 1);  // time first
  const double recording_bytes = samples * columns * sizeof(double);
  if (recording_bytes > max_recording_bytes) {
    found.push_back({"simulation.output_interval",
                     "a time series of at most " + bytes_text(max_recording_bytes) + "; this one could need " +
                         bytes_text(recording_bytes) + " (" + count_text(samples) + " samples × " +
                         count_text(columns) +
                         " columns) — use a longer output_interval, a shorter time_limit or fewer outputs",
                     ""});
  }
  const double work = worst_case_wheelset_steps(m);
  if (work > max_wheelset_steps) {
    found.push_back({"simulation.time_step",
                     "a run of at most " + count_text(max_wheelset_steps) + " wheelset-steps; this one could take " +
                         count_text(work) + " (" + count_text(steps) + " steps × " +
                         std::to_string(m.wheelsets.size()) +
                         " wheelsets) — use a longer time_step, a shorter time_limit or a shorter train",
                     ""});
  }
  return found;
}

}  // namespace labrador
