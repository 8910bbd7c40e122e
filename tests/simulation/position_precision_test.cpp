// Positions are absolute doubles, bounded to ±1e7 m (core/ranges.hpp
// track_position): within that range a stop measures the same wherever on
// the track it happens; beyond it the scenario is refused, since at 1e15 m a
// double's spacing is 0.125 m and a stop would silently lose metres.
#include <gtest/gtest.h>

#include <string>

#include "io/input_error.hpp"
#include "support/scenarios.hpp"

namespace labrador {
namespace {

std::string stop_at(const std::string& position) {
  return "[train]\npreset = \"class158-tare\"\n[environment]\ninitial_speed = \"60 mph\"\ninitial_position = " +
         position + "\n";
}

TEST(PositionPrecision, AStopAtTheEndOfTheRangeMeasuresAsAtTheOrigin) {
  const auto here = testing::load(stop_at("0"));
  const double at_origin = testing::stopping_distance(here, run(here.model, {false}));
  for (const char* far : {"1e7", "-1e7"}) {
    const auto there = testing::load(stop_at(far));
    const double distance = testing::stopping_distance(there, run(there.model, {false}));
    EXPECT_NEAR(distance, at_origin, 1e-3) << far;  // the brief's bound: under a millimetre
  }
}

TEST(PositionPrecision, APositionBeyondTheRangeIsRefused) {
  for (const char* far : {"1.0000001e7", "1e15", "-1e16"}) {
    try {
      testing::load(stop_at(far));
      ADD_FAILURE() << far << " was accepted";
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("environment.initial_position"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace labrador
