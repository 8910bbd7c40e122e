// studies/summary_measures.hpp — a run's summary as a row of numbers.
//
// Walks RunSummary's visit() (simulation/summary.hpp), so a field added
// there becomes a column of every study's runs.csv with no change here.
// Names are the summary.json key paths joined by '.'
// ("energy_J.friction_brake"). Numbers and counts are taken as they are,
// flags as 0 or 1; an optional value the run lacks is NaN. Per-wheelset,
// per-channel and per-sander lists are reduced to the train: for each
// numeric field of the list's items a `.max.` and a `.sum.` column
// ("wheelsets.max.longest_lock_s", "sanding.sanders.sum.sanding_time_s"),
// so every run has the same columns whatever its train. Indices, names and
// the end reason (runs.csv has its own column for it) are not measures.
#pragma once

#include <string>
#include <vector>

#include "simulation/summary.hpp"

namespace labrador::studies {

// The column names, the same for every summary.
std::vector<std::string> measure_names();

// Their SI units as the summary's field list gives them ("m", "1"; "" for counts and flags).
std::vector<std::string> measure_units();

// The values, in the order of measure_names().
std::vector<double> measure_values(const RunSummary& s);

}  // namespace labrador::studies
