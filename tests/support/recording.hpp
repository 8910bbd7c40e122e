// tests/support/recording.hpp — reading a run's time series by column name.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "simulation/recorder.hpp"

namespace labrador::testing {

inline std::size_t column(const Recorder& rec, const std::string& name) {
  if (const auto c = rec.find_column(name)) return *c;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

inline double value(const Recorder& rec, std::size_t row, const std::string& name) {
  return rec.value(row, column(rec, name));
}

inline std::string ws(std::size_t j, const std::string& signal) { return "ws" + std::to_string(j) + "." + signal; }

}  // namespace labrador::testing
