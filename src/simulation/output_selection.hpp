// simulation/output_selection.hpp — which time series a run records: the
// patterns of `simulation.outputs` resolved, once, against the compiled train.
//
// A pattern names a signal (signals.hpp) and, optionally, the places to
// record it at: "speed", "creepage" (every wheelset), "ws3-6.adhesion",
// "veh2.*" — the whole syntax is output_pattern_help below, which `labrador
// params` prints. Columns come out in the order of the signal table, then by
// place, each once, whatever the order and overlap of the patterns: a file's
// layout does not depend on how its selection was written.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "simulation/model.hpp"

namespace labrador {

// The pattern syntax above, for `labrador params`.
inline constexpr std::string_view output_pattern_help =
    "  A pattern is SIGNAL or PLACE.SIGNAL; columns come out in the order below, then by place, each once.\n"
    "    speed            a train signal\n"
    "    creepage         a vehicle or wheelset signal at every vehicle or wheelset\n"
    "    ws3.creepage     wheelset 3 (numbered along the train); ws3-6.adhesion: 3 to 6; ws*.creepage: all\n"
    "    veh2.gradient    vehicle 2; veh2-3.…, veh*.… likewise\n"
    "    veh2.creepage    a wheelset signal at a vehicle: each of its wheelsets\n"
    "    ws1.*, veh2.*    every signal of that place (a vehicle's include its wheelsets'); * alone: everything\n";

// The columns `patterns` select on the train of `m` (its vehicles and
// wheelsets must be compiled). An unknown signal, a place the train does not
// have, a signal at a place of the wrong kind or a malformed pattern is a
// problem at "<path>[i]", listing what exists: ScenarioError has them all.
std::vector<Column> select_outputs(const Model& m, std::span<const std::string> patterns, const std::string& path);

}  // namespace labrador
