// simulation/signals.hpp — every time-series signal labrador can record.
//
// The paper's §5 list (train speed, acceleration, wheel–rail force, wheel
// rotational speed, wheel load, adhesion, gradient, force/load, WSP status,
// sander status, creepage, contact temperature — absolute, and its rise above
// the rail —, friction and dynamic brake demand) plus position, drag and the torques actually transmitted. A signal
// belongs to the train, to each vehicle or to each wheelset; columns are named
// "speed", "veh2.gradient", "ws5.creepage" (wheelsets numbered along the
// train, as in the paper's Fig. 7). Units are plain ASCII ("m/s^2", "N*m"), so
// that spreadsheet and MATLAB importers keep the column names of a CSV intact.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "simulation/model.hpp"
#include "simulation/state.hpp"

namespace labrador {

enum class SignalScope { train, vehicle, wheelset };

// Where a signal that is a plain field of State or StepOutputs lies: its
// value at place 0 and the distance to the next place [bytes] (0 for a train
// signal). A recorder resolves each of its columns to a pointer once, where
// value() would cost a call per column and sample.
struct SignalField {
  const std::byte* first = nullptr;
  std::size_t stride = 0;

  // The double of place `index`, inside the array of structs (or doubles) that holds it.
  [[nodiscard]] const double* at(std::size_t index) const noexcept {
    return reinterpret_cast<const double*>(first + index * stride);
  }
};

// A computed signal's column: the place it is computed at, and where it goes in the row.
struct ComputedRead {
  std::size_t index = 0;
  std::size_t column = 0;
};

struct Signal {
  std::string_view name;
  std::string_view unit;
  SignalScope scope;
  std::string_view meaning;
  double (*value)(const Model&, const State&, const StepOutputs&, std::size_t index);
  // Plain fields only (null where the value is computed): value() is read through it.
  SignalField (*field)(const State&, const StepOutputs&) = nullptr;
  // Computed signals only: row[r.column] = value(r.index) for each of `reads`,
  // value() inlined — one call per signal and sample, not per column.
  void (*values)(const Model&, const State&, const StepOutputs&, std::span<const ComputedRead> reads,
                 double* row) = nullptr;
};

std::span<const Signal> signals() noexcept;
const Signal* find_signal(std::string_view name) noexcept;

}  // namespace labrador
