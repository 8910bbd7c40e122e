// io/csv_writer.hpp — timeseries.csv: the recorded time series as text.
//
// One header line, "time [s],speed [m/s],ws1.creepage [1],…" (units plain
// ASCII, signals.hpp), then a line per sample. Each value is the shortest
// text that reads back to the same double (std::to_chars' text), so a reader
// gets the recorded numbers bit for bit. Lines are built in a buffer handed to
// the stream whole, so the stream does no per-value work.
#pragma once

#include <ostream>

#include "simulation/recorder.hpp"

namespace labrador::io {

void write_timeseries_csv(const Recorder& rec, std::ostream& out);

// One value's text at `p`, exactly what std::to_chars(x) writes, in about two
// thirds of its time; returns its end. `p` needs room for 32 characters: the
// text is moved in fixed-size pieces.
char* write_csv_value(char* p, double x) noexcept;

}  // namespace labrador::io
