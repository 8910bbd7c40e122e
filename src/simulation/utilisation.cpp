#include "simulation/utilisation.hpp"

#include <algorithm>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace labrador {

namespace {
// What it reads: the train's speed and position, and per wheelset its
// wheel–rail force, incoming adhesion and wheel load, in this order.
constexpr std::string_view train_signals[] = {"speed", "position"};
constexpr std::string_view wheelset_signals[] = {"wheel_rail_force", "adhesion", "wheel_load"};
}  // namespace

bool read_by_adhesion_utilisation(const Column& c) noexcept {
  const std::span<const std::string_view> names = c.signal->scope == SignalScope::wheelset
                                                      ? std::span<const std::string_view>(wheelset_signals)
                                                      : std::span<const std::string_view>(train_signals);
  return std::find(names.begin(), names.end(), c.signal->name) != names.end();
}

std::optional<double> adhesion_utilisation(const Model& m, const Recorder& rec, double min_speed, PeakSearch search) {
  const auto speed = rec.find_column(train_signals[0]);
  const auto position = rec.find_column(train_signals[1]);
  if (!speed || !position) return std::nullopt;
  std::vector<std::size_t> force;
  std::vector<std::size_t> mu0;
  std::vector<std::size_t> load;
  for (std::size_t j = 0; j < m.wheelsets.size(); ++j) {
    const std::string ws = "ws" + std::to_string(j + 1) + ".";
    const auto f = rec.find_column(ws + std::string(wheelset_signals[0]));
    const auto a = rec.find_column(ws + std::string(wheelset_signals[1]));
    const auto q = rec.find_column(ws + std::string(wheelset_signals[2]));
    if (!f || !a || !q) return std::nullopt;
    force.push_back(*f);
    mu0.push_back(*a);
    load.push_back(*q);
  }
  std::vector<PeakTracks> tracks(m.wheelsets.size());
  double used = 0.0;
  double available = 0.0;
  for (std::size_t row = 1; row < rec.rows(); ++row) {
    const double v = rec.value(row, *speed);
    if (v < min_speed) continue;
    for (std::size_t j = 0; j < m.wheelsets.size(); ++j) {
      const WheelsetModel& wm = m.wheelsets[j];
      // The condition the wheelset ran on (read at the start of the row's
      // step): its segment's Polach shape at its incoming μ0, sand included.
      AdhesionCondition c = m.adhesion.at(rec.value(row - 1, *position) - wm.offset);
      c.mu0 = rec.value(row, mu0[j]);
      const double wheel_load = 0.5 * rec.value(row, load[j]);
      used += rec.value(row, force[j]);
      available += 2.0 * (search == PeakSearch::full
                              ? polach_peak_force(c, wm.geometry, wm.shear_modulus, wheel_load, v).force
                              : tracked_peak_force(c, wm.geometry, wm.shear_modulus, wheel_load, v, tracks[j]));
    }
  }
  return available > 0.0 ? used / available : 0.0;
}

}  // namespace labrador
