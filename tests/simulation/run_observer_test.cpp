// run()'s observer and cancellation (simulation/run.hpp): called once per
// output sample with the sample's time, and a stop request ends the run
// early with EndReason::cancelled.
#include <gtest/gtest.h>

#include <stop_token>
#include <vector>

#include "simulation/summary.hpp"
#include "support/scenarios.hpp"

namespace labrador {
namespace {

TEST(RunObserver, IsCalledOncePerOutputSampleAtItsTime) {
  const auto s = io::load_default_scenario();
  std::vector<RunProgress> seen;
  RunOptions options;
  options.observer = [&seen](const RunProgress& p) { seen.push_back(p); };
  const RunResult r = run(s.model, options);
  ASSERT_EQ(r.reason, EndReason::standstill);
  const Recorder& rec = *r.recording;
  ASSERT_EQ(seen.size(), rec.rows());
  for (std::size_t row = 0; row < rec.rows(); ++row) {
    EXPECT_EQ(seen[row].time, rec.time(row)) << "row " << row;
    EXPECT_GE(seen[row].fraction, 0.0);
    EXPECT_LE(seen[row].fraction, 1.0);
    EXPECT_GE(seen[row].expected_end_time, seen[row].time);
  }
  EXPECT_EQ(seen.back().speed, 0.0);
  EXPECT_EQ(seen.back().fraction, 1.0) << "at standstill the run is done";

  // The same samples without a recording.
  std::size_t calls = 0;
  RunOptions unrecorded(false);
  unrecorded.observer = [&calls](const RunProgress&) { ++calls; };
  run(s.model, unrecorded);
  EXPECT_EQ(calls, rec.rows());
}

TEST(RunObserver, ProgressEstimateConvergesOnTheStoppingTime) {
  const auto s = io::load_default_scenario();
  std::vector<RunProgress> seen;
  RunOptions options(false);
  options.observer = [&seen](const RunProgress& p) { seen.push_back(p); };
  const RunResult r = run(s.model, options);
  // Half way through the stop the estimate is within a quarter of the truth.
  const RunProgress& half = seen[seen.size() / 2];
  EXPECT_NEAR(half.expected_end_time, r.final_state.time, 0.25 * r.final_state.time);
}

TEST(RunObserver, AStopRequestedFromTheObserverEndsTheRunAsCancelled) {
  const auto s = io::load_default_scenario();
  std::stop_source stop;
  RunOptions options;
  options.stop = stop.get_token();
  options.observer = [&stop](const RunProgress& p) {
    if (p.time >= 10.0) stop.request_stop();
  };
  const RunResult r = run(s.model, options);
  EXPECT_EQ(r.reason, EndReason::cancelled);
  EXPECT_GE(r.final_state.time, 10.0);
  EXPECT_LT(r.final_state.time, 10.0 + s.model.output_interval) << "it stops at the step after the request";
  EXPECT_GT(r.final_state.speed, 0.0);
  const RunSummary summary = summarise(s.model, r);
  EXPECT_EQ(summary.end, EndReason::cancelled);
  EXPECT_FALSE(summary.stopped);
}

TEST(RunObserver, AStopRequestedBeforeTheRunTakesNoStep) {
  const auto s = io::load_default_scenario();
  std::stop_source stop;
  stop.request_stop();
  RunOptions options;
  options.stop = stop.get_token();
  const RunResult r = run(s.model, options);
  EXPECT_EQ(r.reason, EndReason::cancelled);
  EXPECT_EQ(r.final_state.step_count, 0u);
  EXPECT_EQ(r.recording->rows(), 1u) << "the initial sample only";
}

}  // namespace
}  // namespace labrador
