// simulation/events.hpp — what happened during a run, and where.
//
// The discrete events of a run, each with the time and position of the step
// it happened in: WSP releases and re-applications per channel (§3.6), wheel
// locks per wheelset (§2.9), sanders switching on and off (§3.7), dynamic
// brake isolation per channel (§2.6) and the leading wheelset crossing into a
// new adhesion or gradient segment (§2.1). run() finds them by comparing the
// state after each step with the state before it, so step() stays free of
// bookkeeping and allocation.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "simulation/model.hpp"
#include "simulation/state.hpp"

namespace labrador {

enum class EventKind {
  wsp_release,             // a WSP channel released its brakes
  wsp_reapply,             // … and re-applied them
  lock_start,              // a wheelset came to rest while the train moves
  lock_end,                // … and turned again (or the train stopped)
  sander_on,               // a sander began laying sand
  sander_off,              // … and stopped
  dynamic_brake_isolated,  // a WSP channel isolated its vehicle's dynamic brake
  adhesion_segment,        // the leading wheelset entered an adhesion segment
  gradient_segment,        // the leading wheelset entered a gradient segment
};

// What an event's `index` counts: a WSP channel, a wheelset or a segment.
enum class EventSubject { channel, wheelset, segment };

struct RunEvent {
  double time = 0.0;      // end of the step it happened in [s]
  double position = 0.0;  // of the leading wheelset then [m]
  EventKind kind = EventKind::wsp_release;
  std::size_t index = 0;    // 0-based channel, wheelset (sanders: the sanded wheelset) or segment
  std::size_t vehicle = 0;  // 0-based vehicle it belongs to (segments: the leading vehicle)
};

[[nodiscard]] std::string_view event_name(EventKind k) noexcept;
[[nodiscard]] EventSubject event_subject(EventKind k) noexcept;
[[nodiscard]] std::string_view subject_name(EventSubject s) noexcept;

// Remembers the discrete state of the last step. Sized once from the Model,
// so that update() allocates only when `events` outgrows what was reserved.
class EventDetector {
 public:
  EventDetector(const Model& m, const State& initial);

  // After a step that left the state at `s` with outputs `o`; `standstill`:
  // the step ended the run at rest, which ends every lock in progress.
  void update(const Model& m, const State& s, const StepOutputs& o, bool standstill, std::vector<RunEvent>& events);

 private:
  // Log what changed since the last step: on WSP channel `c`, wheelset `j`, sander `k`.
  void channel_changed(const Model& m, const State& s, std::size_t c, std::vector<RunEvent>& events);
  void lock_changed(const Model& m, const State& s, std::size_t j, bool locked, std::vector<RunEvent>& events);
  void sander_changed(const Model& m, const State& s, std::size_t k, std::vector<RunEvent>& events);

  // What a WSP channel's counters and latch were at the last step.
  struct ChannelSeen {
    int releases = 0;
    int reapplications = 0;
    bool isolated = false;
  };

  std::vector<std::size_t> channel_vehicle_;  // per channel
  std::vector<ChannelSeen> channels_;         // per channel
  std::vector<char> locked_;                  // per wheelset
  std::vector<char> laying_;                  // per sander
  std::size_t adhesion_segment_ = 0;
  std::size_t gradient_segment_ = 0;
};

// Room for the events of a typical stop, so that recording them does not
// allocate inside the run loop.
[[nodiscard]] std::size_t expected_event_count(const Model& m) noexcept;

}  // namespace labrador
