#include "simulation/events.hpp"

namespace labrador {

std::string_view event_name(EventKind k) noexcept {
  switch (k) {
    case EventKind::wsp_release:
      return "wsp_release";
    case EventKind::wsp_reapply:
      return "wsp_reapply";
    case EventKind::lock_start:
      return "lock_start";
    case EventKind::lock_end:
      return "lock_end";
    case EventKind::sander_on:
      return "sander_on";
    case EventKind::sander_off:
      return "sander_off";
    case EventKind::dynamic_brake_isolated:
      return "dynamic_brake_isolated";
    case EventKind::adhesion_segment:
      return "adhesion_segment";
    case EventKind::gradient_segment:
      return "gradient_segment";
  }
  return "unknown";
}

EventSubject event_subject(EventKind k) noexcept {
  switch (k) {
    case EventKind::wsp_release:
    case EventKind::wsp_reapply:
    case EventKind::dynamic_brake_isolated:
      return EventSubject::channel;
    case EventKind::lock_start:
    case EventKind::lock_end:
    case EventKind::sander_on:
    case EventKind::sander_off:
      return EventSubject::wheelset;
    case EventKind::adhesion_segment:
    case EventKind::gradient_segment:
      return EventSubject::segment;
  }
  return EventSubject::segment;
}

std::string_view subject_name(EventSubject s) noexcept {
  switch (s) {
    case EventSubject::channel:
      return "channel";
    case EventSubject::wheelset:
      return "wheelset";
    case EventSubject::segment:
      return "segment";
  }
  return "unknown";
}

EventDetector::EventDetector(const Model& m, const State& initial)
    : channel_vehicle_(m.channel_count),
      channels_(m.channel_count),
      locked_(m.wheelsets.size(), 0),
      laying_(m.sanders.size(), 0),
      adhesion_segment_(m.adhesion.index_at(initial.position)),
      gradient_segment_(m.gradient.index_at(initial.position)) {
  for (std::size_t c = 0; c < m.channel_count; ++c) channel_vehicle_[c] = channel_vehicle(m, c);
}

void EventDetector::update(const Model& m, const State& s, const StepOutputs& o, bool standstill,
                           std::vector<RunEvent>& events) {
  // Each loop only compares; what changed is logged out of line, so that the
  // common step, where nothing changes, stays a short run of loads. Range-for
  // and pointers taken once keep the arrays' bounds in registers: the logging
  // calls could change the vectors, as far as the compiler knows, and indexing
  // them would reload their bounds at every iteration.
  const ChannelSeen* seen = channels_.data();
  std::size_t c = 0;
  for (const WspState& w : s.wsp) {
    if (w.releases != seen[c].releases || w.reapplications != seen[c].reapplications ||
        w.dynamic_brake_isolated != seen[c].isolated) {
      channel_changed(m, s, c, events);
    }
    ++c;
  }
  const char* was_locked = locked_.data();
  std::size_t j = 0;
  for (const WheelsetOutputs& w : o.wheelsets) {
    // §2.9: once the train is at rest every braked wheel is held at ω = 0,
    // which is no lock: the stop ends the locks in progress.
    const bool locked = w.locked && !standstill;
    if (locked != static_cast<bool>(was_locked[j])) lock_changed(m, s, j, locked, events);
    ++j;
  }
  // §3.7: sanders, named by the wheelset they sand.
  const char* was_laying = laying_.data();
  std::size_t k = 0;
  for (const SanderState& sander : s.sanders) {
    if (sander.laying != static_cast<bool>(was_laying[k])) sander_changed(m, s, k, events);
    ++k;
  }
  // §2.1: segment boundaries under the leading wheelset.
  const std::size_t adhesion = m.adhesion.index_at(s.position, adhesion_segment_);
  if (adhesion != adhesion_segment_) {
    events.push_back({s.time, s.position, EventKind::adhesion_segment, adhesion, 0});
    adhesion_segment_ = adhesion;
  }
  const std::size_t gradient = m.gradient.index_at(s.position, gradient_segment_);
  if (gradient != gradient_segment_) {
    events.push_back({s.time, s.position, EventKind::gradient_segment, gradient, 0});
    gradient_segment_ = gradient;
  }
}

void EventDetector::lock_changed(const Model& m, const State& s, std::size_t j, bool locked,
                                 std::vector<RunEvent>& events) {
  events.push_back({s.time, s.position, locked ? EventKind::lock_start : EventKind::lock_end, j,
                    static_cast<std::size_t>(m.wheelsets[j].vehicle)});
  locked_[j] = locked;
}

void EventDetector::sander_changed(const Model& m, const State& s, std::size_t k, std::vector<RunEvent>& events) {
  const bool laying = s.sanders[k].laying;
  const std::size_t j = m.sanders[k].wheelset;
  events.push_back({s.time, s.position, laying ? EventKind::sander_on : EventKind::sander_off, j,
                    static_cast<std::size_t>(m.wheelsets[j].vehicle)});
  laying_[k] = laying;
}

void EventDetector::channel_changed(const Model& m, const State& s, std::size_t c, std::vector<RunEvent>& events) {
  const WspState& w = s.wsp[c];
  const std::size_t vehicle = channel_vehicle_[c];
  const auto add = [&](EventKind kind) { events.push_back({s.time, s.position, kind, c, vehicle}); };
  // §3.6: the controller counts its cycles; one event per count, so the log
  // and the summary's counters agree by construction.
  ChannelSeen& seen = channels_[c];
  for (; seen.releases < w.releases; ++seen.releases) add(EventKind::wsp_release);
  for (; seen.reapplications < w.reapplications; ++seen.reapplications) add(EventKind::wsp_reapply);
  // §2.6: isolation is latched; it matters only where a dynamic brake is fitted.
  if (w.dynamic_brake_isolated && !seen.isolated && channel_has_dynamic_brake(m, c))
    add(EventKind::dynamic_brake_isolated);
  seen.isolated = w.dynamic_brake_isolated;
}

std::size_t expected_event_count(const Model& m) noexcept {
  // The benchmark stops (100 mph, emergency, μ0 = 0.05 throughout, WSP on
  // every wheelset) give about 190 events per channel and a few per sander.
  return 64 + 256 * m.channel_count + 16 * m.wheelsets.size() + 64 * m.sanders.size();
}

}  // namespace labrador
