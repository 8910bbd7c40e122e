#include "simulation/recorder.hpp"

#include <algorithm>
#include <cmath>

namespace labrador {
namespace {

bool selected(const Model& m, const Signal& s) {
  return m.outputs.empty() || std::find(m.outputs.begin(), m.outputs.end(), s.name) != m.outputs.end();
}

}  // namespace

Recorder::Recorder(const Model& m) {
  for (const Signal& s : signals()) {
    if (!selected(m, s)) continue;
    switch (s.scope) {
      case SignalScope::train:
        columns_.push_back({std::string(s.name), &s, 0});
        break;
      case SignalScope::vehicle:
        for (std::size_t i = 0; i < m.vehicles.size(); ++i) {
          columns_.push_back({"veh" + std::to_string(i + 1) + "." + std::string(s.name), &s, i});
        }
        break;
      case SignalScope::wheelset:
        for (std::size_t j = 0; j < m.wheelsets.size(); ++j) {
          columns_.push_back({"ws" + std::to_string(j + 1) + "." + std::string(s.name), &s, j});
        }
        break;
    }
  }
  // Reserve for a stop of up to 300 s (or the time limit, if shorter).
  const double expected = std::min(m.time_limit, 300.0) / m.output_interval + 2.0;
  values_.reserve(static_cast<std::size_t>(std::ceil(expected)) * (columns_.size() + 1));
}

void Recorder::sample(const Model& m, const State& s, const StepOutputs& o) {
  values_.push_back(s.time);
  for (const Column& c : columns_) values_.push_back(c.signal->value(m, s, o, c.index));
}

}  // namespace labrador
