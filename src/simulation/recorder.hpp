// simulation/recorder.hpp — the time series of a run, in memory.
//
// Columns are chosen once from the model's `outputs` (signals.hpp); a sample
// appends one row. Rows are stored contiguously (row-major) with capacity
// reserved for the expected duration, so sampling rarely allocates.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "simulation/signals.hpp"

namespace labrador {

struct Column {
  std::string name;  // "speed", "veh1.gradient", "ws3.creepage"
  const Signal* signal = nullptr;
  std::size_t index = 0;  // vehicle or wheelset index
};

class Recorder {
 public:
  explicit Recorder(const Model& m);

  void sample(const Model& m, const State& s, const StepOutputs& o);

  [[nodiscard]] const std::vector<Column>& columns() const noexcept { return columns_; }
  [[nodiscard]] std::size_t rows() const noexcept { return columns_.empty() ? 0 : values_.size() / (columns_.size() + 1); }
  [[nodiscard]] double time(std::size_t row) const noexcept { return values_[row * (columns_.size() + 1)]; }
  [[nodiscard]] double value(std::size_t row, std::size_t column) const noexcept {
    return values_[row * (columns_.size() + 1) + 1 + column];
  }

 private:
  std::vector<Column> columns_;
  std::vector<double> values_;  // per row: time, then each column
};

}  // namespace labrador
