// io/key_bounds.hpp — the bounds the field list gives a scenario key.
//
// A Monte Carlo study clips its draws to the bounds of the key it varies
// (studies/study_spec.hpp), so that a normal μ0 never draws a negative
// value; this finds them by walking the scenario's field list (core/fields.hpp)
// along a dotted key path as `--set` takes it (indices are skipped: every
// item of an array of tables has the same fields). Per-vehicle keys under
// train.all_vehicles and train.overrides[] are the vehicle's.
#pragma once

#include <optional>
#include <string_view>

#include "core/fields.hpp"

namespace labrador::io {

// In SI; integers as a closed interval. None for a key that is not a number
// (or names no field: the reader reports that when the study runs).
std::optional<Bounds> key_bounds(std::string_view key);

}  // namespace labrador::io
