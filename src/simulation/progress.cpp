#include "simulation/progress.hpp"

#include <algorithm>

namespace labrador {

RunProgress run_progress(const Model& m, const State& s) noexcept {
  RunProgress p{s.time, s.position, s.speed, m.time_limit, 0.0};
  const double deceleration = s.time > 0.0 ? (m.initial_speed - s.speed) / s.time : 0.0;
  if (deceleration > 0.0) p.expected_end_time = std::min(p.expected_end_time, s.time + s.speed / deceleration);
  const double distance_left = m.initial_position + m.distance_limit - s.position;
  if (s.speed > 0.0) p.expected_end_time = std::min(p.expected_end_time, s.time + distance_left / s.speed);
  p.expected_end_time = std::max(p.expected_end_time, s.time);
  p.fraction = p.expected_end_time > 0.0 ? s.time / p.expected_end_time : 0.0;
  return p;
}

}  // namespace labrador
