#include "simulation/recorder.hpp"

#include <algorithm>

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
  constexpr std::size_t block_values = 64 * 1024 / sizeof(double);
  row_length_ = columns_.size() + 1;
  rows_per_block_ = std::max<std::size_t>(1, block_values / row_length_);
}

std::optional<std::size_t> Recorder::find_column(std::string_view name) const noexcept {
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (columns_[c].name == name) return c;
  }
  return std::nullopt;
}

void Recorder::sample(const Model& m, const State& s, const StepOutputs& o) {
  if (rows_ % rows_per_block_ == 0) blocks_.push_back(std::make_unique_for_overwrite<double[]>(rows_per_block_ * row_length_));
  double* row = blocks_.back().get() + (rows_ % rows_per_block_) * row_length_;
  *row++ = s.time;
  for (const Column& c : columns_) *row++ = c.signal->value(m, s, o, c.index);
  ++rows_;
}

}  // namespace labrador
