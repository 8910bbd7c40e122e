#include "io/progress_line.hpp"

#include <cmath>

#include <fmt/format.h>

namespace labrador::io {

std::string progress_line(const RunProgress& p, double wall_elapsed) {
  std::string line = fmt::format("  t = {:.1f} s  v = {:.1f} m/s  x = {:.0f} m  {:.0f} %", p.time, p.speed, p.position,
                                 100.0 * p.fraction);
  if (p.time > 0.0) {
    const double left = wall_elapsed * (p.expected_end_time - p.time) / p.time;
    line += fmt::format("  about {:.0f} s left", std::ceil(left));
  }
  return line;
}

std::string batch_progress_line(std::size_t finished, std::size_t total, std::size_t started_with,
                                double wall_elapsed) {
  std::string line = fmt::format(
      "  [{}/{}] runs  {:.0f} %  {:.1f} s", finished, total,
      total == 0 ? 100.0 : 100.0 * static_cast<double>(finished) / static_cast<double>(total), wall_elapsed);
  if (finished > started_with) {
    const double per_run = wall_elapsed / static_cast<double>(finished - started_with);
    line += fmt::format("  about {:.0f} s left", std::ceil(per_run * static_cast<double>(total - finished)));
  }
  return line;
}

}  // namespace labrador::io
