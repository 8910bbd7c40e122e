#include "simulation/recorder.hpp"

#include <algorithm>

namespace labrador {

Recorder::Recorder(const Model& m) : columns_(m.outputs) {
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
  if (rows_ % rows_per_block_ == 0)
    blocks_.push_back(std::make_unique_for_overwrite<double[]>(rows_per_block_ * row_length_));
  double* row = blocks_.back().get() + (rows_ % rows_per_block_) * row_length_;
  *row++ = s.time;
  for (const Column& c : columns_) *row++ = c.signal->value(m, s, o, c.index);
  ++rows_;
}

}  // namespace labrador
