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

}  // namespace labrador::io
