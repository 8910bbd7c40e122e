#include "io/events_csv.hpp"

#include <fmt/format.h>

namespace labrador::io {

void write_events_csv(const std::vector<RunEvent>& events, std::ostream& out) {
  out << "time [s],position [m],event,subject,number,vehicle\n";
  for (const RunEvent& e : events) {
    out << fmt::format("{},{},{},{},{},{}\n", e.time, e.position, event_name(e.kind),
                       subject_name(event_subject(e.kind)), e.index + 1, e.vehicle + 1);
  }
}

}  // namespace labrador::io
