// simulation/utilisation.hpp — the adhesion a run used against what the rail
// could give (UIC 541-05's measure of a WSP, in its strict form).
//
// Σ wheel–rail force against Σ of the Polach curve's peak (what the rail
// could give) at the speed of each time-series sample above `min_speed`,
// drag not counted. The incoming adhesion of each wheelset, sand included, is
// what the rail could give it. Taken from the recording at the output
// interval rather than accumulated per step: one full peak search costs
// about 17 force evaluations (wheelset/contact_patch.hpp), more than a step
// does; followed from sample to sample (simulation/peak_tracking.hpp), one
// or two, the utilisation within 1e-9 relative of the full search's.
#pragma once

#include <optional>

#include "simulation/model.hpp"
#include "simulation/peak_tracking.hpp"
#include "simulation/recorder.hpp"

namespace labrador {

// The signals it reads: position, speed, and per wheelset wheel_rail_force,
// adhesion and wheel_load.
[[nodiscard]] bool read_by_adhesion_utilisation(const Column& c) noexcept;

// Empty when the recording lacks a signal it needs (above).
[[nodiscard]] std::optional<double> adhesion_utilisation(const Model& m, const Recorder& rec, double min_speed = 2.0,
                                                         PeakSearch search = PeakSearch::tracked);

}  // namespace labrador
