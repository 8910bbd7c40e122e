#include "simulation/heap_bytes.hpp"

namespace labrador {

std::size_t heap_bytes(const VehicleModel& v) noexcept {
  return heap_bytes(v.name) + field_heap_bytes(v.dynamic_brake) + field_heap_bytes(v.wsp) +
         field_heap_bytes(v.load_transfer);
}

std::size_t heap_bytes(const SanderModel& s) noexcept { return field_heap_bytes(s.params); }

std::size_t heap_bytes(const ChannelSummary& c) noexcept { return heap_bytes(c.wheelsets); }

std::size_t heap_bytes(const WarningSummary& w) noexcept { return heap_bytes(w.key) + heap_bytes(w.message); }

std::size_t heap_bytes(const Column& c) noexcept { return heap_bytes(c.name); }

std::size_t heap_bytes(const Scenario& s) noexcept { return field_heap_bytes(s); }

std::size_t heap_bytes(const Model& m) noexcept {
  return heap_bytes(m.vehicles) + heap_bytes(m.wheelsets) + heap_bytes(m.sanders) + field_heap_bytes(m.blending) +
         m.adhesion.heap_bytes() + m.gradient.heap_bytes() + m.brake_demand.heap_bytes() + heap_bytes(m.outputs) +
         heap_bytes(m.wheelset_batches);
}

std::size_t heap_bytes(const State& s) noexcept {
  return heap_bytes(s.wheelsets) + heap_bytes(s.delay_line) + heap_bytes(s.wsp) + heap_bytes(s.reference_speed) +
         heap_bytes(s.sampled_wheel_speed) + heap_bytes(s.sampled_reference_speed) + heap_bytes(s.radar) +
         heap_bytes(s.cylinder_pressure) + heap_bytes(s.air) + heap_bytes(s.sanders) + heap_bytes(s.adhesion_map);
}

std::size_t heap_bytes(const RunResult& r) noexcept {
  return heap_bytes(r.failure) + heap_bytes(r.final_state) + heap_bytes(r.statistics.wheelsets) + heap_bytes(r.events) +
         (r.recording ? r.recording->heap_bytes() : 0);
}

std::size_t heap_bytes(const RunSummary& s) noexcept {
  return (s.failure ? heap_bytes(*s.failure) : 0) + heap_bytes(s.wsp.channels) + heap_bytes(s.sanding.sanders) +
         heap_bytes(s.wheelsets) + heap_bytes(s.warnings);
}

}  // namespace labrador
