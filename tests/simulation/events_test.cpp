// The event log of a run (simulation/events.hpp): it agrees with the
// controllers' own counters and the summary, pairs every lock, is in time
// order, lies within the run, and is found without reallocating.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "io/embedded_files.hpp"
#include "simulation/summary.hpp"
#include "support/scenarios.hpp"

namespace labrador {
namespace {

io::LoadedScenario library(const std::string& path) {
  return testing::load(std::string(*io::find_embedded_file(path + ".toml")));
}

std::vector<RunEvent> of(const RunResult& r, EventKind kind, std::size_t index) {
  std::vector<RunEvent> found;
  for (const RunEvent& e : r.events) {
    if (e.kind == kind && e.index == index) found.push_back(e);
  }
  return found;
}

void expect_ordered_and_within_the_run(const Model& m, const RunResult& r) {
  ASSERT_FALSE(r.events.empty());
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    const RunEvent& e = r.events[i];
    if (i > 0) {
      EXPECT_GE(e.time, r.events[i - 1].time) << "event " << i << " out of order";
    }
    EXPECT_GT(e.time, 0.0);
    EXPECT_LE(e.time, r.final_state.time);
    EXPECT_GE(e.position, m.initial_position);
    EXPECT_LE(e.position, r.final_state.position);
  }
}

TEST(Events, WspReleasesAndReapplicationsMatchTheSummaryPerChannel) {
  const auto s = library("library/class158-low-adhesion-wsp");
  const RunResult r = run(s.model, {false});
  const RunSummary summary = summarise(s.model, r);
  expect_ordered_and_within_the_run(s.model, r);
  int releases = 0;
  for (const ChannelSummary& c : summary.wsp.channels) {
    const std::vector<RunEvent> released = of(r, EventKind::wsp_release, c.channel);
    const std::vector<RunEvent> reapplied = of(r, EventKind::wsp_reapply, c.channel);
    EXPECT_GT(c.releases, 5);
    EXPECT_EQ(static_cast<int>(released.size()), c.releases) << "channel " << c.channel + 1;
    EXPECT_EQ(static_cast<int>(reapplied.size()), c.reapplications) << "channel " << c.channel + 1;
    // Release, re-apply, release, …: each re-application follows its release.
    for (std::size_t k = 0; k < reapplied.size(); ++k) {
      EXPECT_GT(reapplied[k].time, released[k].time);
      if (k + 1 < released.size()) {
        EXPECT_GT(released[k + 1].time, reapplied[k].time);
      }
    }
    for (const RunEvent& e : released) EXPECT_EQ(e.vehicle, channel_vehicle(s.model, c.channel));
    releases += c.releases;
  }
  EXPECT_EQ(releases, summary.wsp.cycles);
}

TEST(Events, LocksComeInStartEndPairsThatAddUpToTheLockedTime) {
  const auto s = library("library/class158-low-adhesion-no-wsp");
  const RunResult r = run(s.model, {false});
  ASSERT_EQ(r.reason, EndReason::standstill);
  expect_ordered_and_within_the_run(s.model, r);
  const double dt = s.model.time_step;
  std::size_t locks = 0;
  for (std::size_t j = 0; j < s.model.wheelsets.size(); ++j) {
    std::vector<RunEvent> events;
    for (const RunEvent& e : r.events) {
      if ((e.kind == EventKind::lock_start || e.kind == EventKind::lock_end) && e.index == j) events.push_back(e);
    }
    ASSERT_EQ(events.size() % 2, 0u) << "wheelset " << j + 1 << ": every lock ends, at the latest with the stop";
    double locked = 0.0;
    for (std::size_t k = 0; k < events.size(); k += 2) {
      EXPECT_EQ(events[k].kind, EventKind::lock_start);
      EXPECT_EQ(events[k + 1].kind, EventKind::lock_end);
      locked += events[k + 1].time - events[k].time;
    }
    // A lock that lasts to the stop counts its last step in the statistics
    // too: within one step per lock.
    const double expected = r.statistics.wheelsets[j].locked_time;
    EXPECT_NEAR(locked, expected, dt * static_cast<double>(events.size() / 2) + 1e-9) << "wheelset " << j + 1;
    locks += events.size() / 2;
  }
  EXPECT_GT(locks, 0u);
}

TEST(Events, TheLeadingWheelsetCrossingASegmentBoundaryIsLoggedWhereItHappens) {
  const auto s = io::load_default_scenario();
  const RunResult r = run(s.model, {false});
  const std::vector<RunEvent> entered = of(r, EventKind::adhesion_segment, 1);
  ASSERT_EQ(entered.size(), 1u);
  const double boundary = s.scenario.environment.adhesion[1].from;
  // Logged at the end of the step that crossed it.
  EXPECT_GE(entered.front().position, boundary);
  EXPECT_LT(entered.front().position - s.model.initial_speed * s.model.time_step, boundary);
}

TEST(Events, DynamicBrakeIsolationOnlyWhereADynamicBrakeIsFitted) {
  const auto s = library("library/emu4-low-adhesion-blending");
  const RunResult r = run(s.model, {false});
  const RunSummary summary = summarise(s.model, r);
  std::size_t with_brake = 0;
  std::size_t isolated = 0;
  for (const ChannelSummary& c : summary.wsp.channels) {
    const bool fitted = channel_has_dynamic_brake(s.model, c.channel);
    EXPECT_EQ(c.dynamic_brake_isolated.has_value(), fitted) << "channel " << c.channel + 1;
    with_brake += fitted;
    const std::size_t events = of(r, EventKind::dynamic_brake_isolated, c.channel).size();
    EXPECT_EQ(events, c.dynamic_brake_isolated.value_or(false) ? 1u : 0u) << "channel " << c.channel + 1;
    isolated += events;
  }
  EXPECT_GT(with_brake, 0u);
  EXPECT_LT(with_brake, summary.wsp.channels.size()) << "the PTSO has no dynamic brake";
  EXPECT_GT(isolated, 0u) << "the scenario slides enough to isolate some";
}

TEST(Events, SandersSwitchOnAndOffInTurn) {
  const auto s = library("library/class158-low-adhesion-wsp-sanding");
  const RunResult r = run(s.model, {false});
  ASSERT_FALSE(s.model.sanders.empty());
  for (const SanderModel& sander : s.model.sanders) {
    const std::vector<RunEvent> on = of(r, EventKind::sander_on, sander.wheelset);
    const std::vector<RunEvent> off = of(r, EventKind::sander_off, sander.wheelset);
    ASSERT_FALSE(on.empty());
    EXPECT_GE(on.size(), off.size());
    EXPECT_LE(on.size(), off.size() + 1);
    for (std::size_t k = 0; k < off.size(); ++k) EXPECT_GT(off[k].time, on[k].time);
  }
}

TEST(Events, TheBenchmarkStopFitsInWhatTheRunReserves) {
  // The worst of the library for events: WSP cycling on every wheelset over
  // the whole stop. The log must not grow (reallocate) inside the loop.
  const auto s = library("benchmark/stop-4car");
  const RunResult r = run(s.model, {false});
  EXPECT_GT(r.events.size(), 1000u);
  EXPECT_EQ(r.events.capacity(), expected_event_count(s.model));
}

}  // namespace
}  // namespace labrador
