// core/ranges.hpp — physical ranges shared by several modules' field lists.
//
// A quantity that appears in more than one module (a train speed, a brake
// demand, a track position) gets its range from here, so that the bounds of
// all its fields agree. Module-specific ranges sit with their fields.
#pragma once

#include <cstddef>
#include <string_view>

#include "core/fields.hpp"

namespace labrador {

// Train speeds [m/s]: the fastest trains in service run at ~100 m/s (360 km/h).
inline constexpr double max_train_speed = 150.0;
inline constexpr std::string_view train_speed_reason = "the fastest trains run at ~100 m/s, 360 km/h";
inline constexpr Bounds train_speed_range = above(0.0, max_train_speed, train_speed_reason);
inline constexpr Bounds train_speed_or_zero_range = between(0.0, max_train_speed, train_speed_reason);

// Brake demands [m/s²]: emergency brakes ask ~12-15 %g; above ~30 %g no
// wheel–rail adhesion could deliver it.
inline constexpr Bounds brake_demand_range =
    between(0.0, 3.0, "emergency brakes ask 12-15 %g; no wheel–rail adhesion gives 30 %g");

// Track positions [m]: the train, its segments and schedules lie within
// ±10 000 km of the origin. There doubles are spaced 2e-9 m apart, so the
// rounding of a million steps' travel stays below 1 mm of stopping distance
// (at 1e15 m the spacing is 0.125 m and a stop loses metres; at 1e16 m, all).
inline constexpr Bounds track_position =
    between(-1e7, 1e7, "longer than any line; positions stay exact to 2e-9 m, the double spacing");

// Ratios of a slide (creepage) to the train speed: 0 rolling, 1 locked.
inline constexpr Bounds slide_ratio = above(0.0, 1.0, "a slide is a fraction of the train speed (1: locked)");

// Wheelsets of one vehicle: eight-axle locomotives are the most there are.
inline constexpr int max_vehicle_wheelsets = 16;

// Times since the start of a run [s]: a day, while even a stop from 150 m/s
// at a feeble 0.01 m/s² is over in 4 h.
inline constexpr double max_run_time = 86400.0;
inline constexpr std::string_view run_time_reason = "a day; a stop from 150 m/s at 0.01 m/s² lasts 4 h";
inline constexpr Bounds run_time = between(0.0, max_run_time, run_time_reason);

// Vehicles of a whole train: the longest trains ever run had ~680 wagons.
inline constexpr std::size_t max_train_vehicles = 1000;

// Durations of controller timers and delays [s].
inline constexpr Bounds controller_time = between(0.0, 10.0, "WSP and brake timers act within a second or two");

}  // namespace labrador
