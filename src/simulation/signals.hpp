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

struct Signal {
  std::string_view name;
  std::string_view unit;
  SignalScope scope;
  std::string_view meaning;
  double (*value)(const Model&, const State&, const StepOutputs&, std::size_t index);
};

std::span<const Signal> signals() noexcept;
const Signal* find_signal(std::string_view name) noexcept;

}  // namespace labrador
