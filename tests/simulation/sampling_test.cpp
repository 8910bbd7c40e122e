// tests/simulation/sampling_test.cpp — when a run samples its time series:
// at t = 0, at every multiple of the output interval (counted in steps), and
// at the step that ends the run.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "simulation/run.hpp"
#include "support/scenarios.hpp"

namespace labrador {
namespace {

TEST(Sampling, RowsFallOnEveryOutputIntervalAndAtTheEnd) {
  // 7 steps of 3 ms per sample: an off-by-one in the step count moves every row.
  const auto s = testing::load(
      "[train]\npreset = \"class158-tare\"\n"
      "[simulation]\ntime_step = \"3 ms\"\noutput_interval = \"21 ms\"\noutputs = [\"speed\"]\n");
  const RunResult r = run(s.model);
  ASSERT_EQ(r.reason, EndReason::standstill);
  const Recorder& rec = *r.recording;
  ASSERT_GT(rec.rows(), 100u);
  const std::size_t last = rec.rows() - 1;
  for (std::size_t row = 0; row < last; ++row) {
    EXPECT_NEAR(rec.time(row), 0.021 * static_cast<double>(row), 1e-9) << "row " << row;
  }
  // The standstill falls within a step, after the last whole interval and before the next.
  EXPECT_EQ(rec.time(last), r.final_state.time);
  EXPECT_GT(rec.time(last), rec.time(last - 1));
  EXPECT_LE(rec.time(last), rec.time(last - 1) + 0.021 + 1e-9);
  EXPECT_EQ(rec.value(last, 0), 0.0) << "the last row is the train at rest";
}

}  // namespace
}  // namespace labrador
