// io/events_csv.hpp — a run's event log as events.csv (simulation/events.hpp).
//
// One row per event, in time order:
//   time [s],position [m],event,subject,number,vehicle
// e.g. "12.345,412.5,wsp_release,channel,3,2": WSP channel 3, on vehicle 2,
// released its brakes at 12.345 s with the leading wheelset at 412.5 m.
// `subject` says what `number` counts (channel, wheelset or segment); numbers
// are 1-based as in every other output (ws1, veh1).
#pragma once

#include <ostream>
#include <vector>

#include "simulation/events.hpp"

namespace labrador::io {

void write_events_csv(const std::vector<RunEvent>& events, std::ostream& out);

}  // namespace labrador::io
