// A run ends at standstill, or at its time or distance limit.
#include <gtest/gtest.h>

#include "support/recording.hpp"
#include "support/scenarios.hpp"

namespace labrador {
namespace {

const std::string coasting =
    "name = \"coast\"\n[train]\npreset = \"class158-tare\"\n"
    "[environment]\ninitial_speed = \"60 mph\"\nbrake_demand = { demand = \"release\" }\n";

TEST(StopConditions, ARunEndsAtItsTimeLimit) {
  const auto s = testing::load(coasting + "[simulation]\ntime_limit = \"20 s\"\ndistance_limit = \"5 km\"\n");
  const RunResult r = run(s.model);
  EXPECT_EQ(r.reason, EndReason::time_limit);
  EXPECT_NEAR(r.final_state.time, 20.0, s.model.time_step);
  EXPECT_GT(r.final_state.speed, 20.0);                                                // still running: drag alone
  EXPECT_NEAR(r.recording->time(r.recording->rows() - 1), r.final_state.time, 1e-12);  // the end is recorded
}

TEST(StopConditions, ARunEndsAtItsDistanceLimit) {
  const auto s = testing::load(coasting + "[simulation]\ndistance_limit = \"300 m\"\n");
  const RunResult r = run(s.model);
  EXPECT_EQ(r.reason, EndReason::distance_limit);
  EXPECT_GE(testing::stopping_distance(s, r), 300.0);
  EXPECT_LT(testing::stopping_distance(s, r), 300.0 + 27.0 * s.model.time_step);
}

TEST(StopConditions, AScheduleByPositionBrakesFromThatPosition) {
  const auto s = testing::load(
      "name = \"schedule\"\n[train]\npreset = \"class158-tare\"\n"
      "[environment]\ninitial_speed = \"60 mph\"\n"
      "brake_demand = { demand = \"release\", schedule = [{ position = \"200 m\", demand = \"notch 3\" }] }\n"
      "[simulation]\noutput_interval = \"5 ms\"\n");
  const RunResult r = run(s.model);
  const Recorder& rec = *r.recording;
  ASSERT_EQ(r.reason, EndReason::standstill);
  for (std::size_t row = 1; row < rec.rows(); ++row) {
    // The demand of a row was read at the position at the start of its step.
    const bool past = testing::value(rec, row - 1, "position") >= 200.0;
    ASSERT_EQ(testing::value(rec, row, "brake_demand") > 0.0, past) << "t = " << rec.time(row);
  }
  EXPECT_GT(testing::stopping_distance(s, r), 200.0);
}

}  // namespace
}  // namespace labrador
