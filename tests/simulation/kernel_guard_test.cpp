// The accuracy guard of the fast Polach kernel (docs/model.md §Numerics,
// "Fast kernel"): every runnable scenario of scenarios/ is run with the
// reference kernel (the C library's exp and atan), with an ensemble of
// reference runs whose initial speed is moved by k·1e-12 (what rounding alone
// does to the stop), and with the fast kernel that runs use. A stop without
// WSP releases must agree to 1e-9; a stop with them is discontinuous in its
// inputs, so the fast kernel must stay within the ensemble's own spread.
// And the lanes (wheelset/lanes.hpp): one wheelset at a time or four side by
// side record the same.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <span>

#include "io/scenario_library.hpp"
#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"
#include "wheelset/lanes.hpp"

namespace labrador {
namespace {

struct Stop {
  double distance = 0.0;  // [m]
  int cycles = 0;         // WSP releases over all channels
};

Stop stop_with(Model m, PolachKernel kernel, double speed_factor) {
  m.polach_kernel = kernel;
  m.initial_speed *= speed_factor;
  const RunResult r = run(m, {false});
  Stop s{stopping_distance(m, r), 0};
  for (const WspState& w : r.final_state.wsp) s.cycles += w.releases;
  return s;
}

// Rounding-level moves of the initial speed: (1 + k·1e-12), k = ±1 … ±3.
constexpr int ensemble_half = 3;
// A stop with WSP may differ from the reference by this multiple of the largest
// move the ensemble shows (the fast kernel is one more member of it).
constexpr double spread_factor = 3.0;
// Without WSP releases the stop is a smooth function of the kernel: 1e-9.
constexpr double smooth_tolerance = 1e-9;

TEST(KernelGuard, EveryScenarioStopsWithinWhatRoundingAloneMoves) {
  int scenarios = 0;
  int with_wsp = 0;
  std::printf("%-44s %14s %6s %10s %9s %10s %6s\n", "scenario", "distance [m]", "cycles", "spread", "cycles", "fast",
              "cycles");
  for (const io::LibraryEntry& e : io::library_entries()) {
    if (e.kind == io::LibraryKind::preset || e.kind == io::LibraryKind::study) continue;
    SCOPED_TRACE(e.name);
    const io::LoadedScenario s =
        io::load_scenario_file(std::filesystem::path(LABRADOR_SOURCE_DIR) / "scenarios" / std::string(e.path));
    const Stop reference = stop_with(s.model, PolachKernel::reference, 1.0);
    double spread = 0.0;  // largest relative move of the distance in the ensemble
    int fewest = reference.cycles;
    int most = reference.cycles;
    for (int k = -ensemble_half; k <= ensemble_half; ++k) {
      if (k == 0) continue;
      const Stop moved = stop_with(s.model, PolachKernel::reference, 1.0 + k * 1e-12);
      spread = std::max(spread, std::fabs(moved.distance - reference.distance) / reference.distance);
      fewest = std::min(fewest, moved.cycles);
      most = std::max(most, moved.cycles);
    }
    const Stop fast = stop_with(s.model, PolachKernel::fast, 1.0);
    const double error = std::fabs(fast.distance - reference.distance) / reference.distance;
    std::printf("%-44s %14.6f %6d %10.2e %4d-%-4d %10.2e %6d\n", e.name.c_str(), reference.distance, reference.cycles,
                spread, fewest, most, error, fast.cycles);
    ++scenarios;
    if (reference.cycles == 0 && most == 0) {
      EXPECT_EQ(fast.cycles, 0);
      EXPECT_LE(error, smooth_tolerance);
      continue;
    }
    ++with_wsp;
    EXPECT_LE(error, std::max(spread_factor * spread, smooth_tolerance));
    const int width = most - fewest;
    EXPECT_GE(fast.cycles, fewest - width);
    EXPECT_LE(fast.cycles, most + width);
  }
  EXPECT_GE(scenarios, 20);
  EXPECT_GE(with_wsp, 5);
}

// How many recorded values of `m` differ, bit for bit, between stepping its
// wheelsets one at a time and four side by side (Model::lane_width).
int differing_one_at_a_time_or_four(Model m) {
  m.lane_width = 1;
  const RunResult one = run(m);
  m.lane_width = lanes::lane_width;
  const RunResult four = run(m);
  EXPECT_TRUE(one.recording && four.recording);
  EXPECT_EQ(one.recording->rows(), four.recording->rows());
  EXPECT_EQ(std::bit_cast<std::uint64_t>(one.final_state.position),
            std::bit_cast<std::uint64_t>(four.final_state.position));
  EXPECT_EQ(one.events.size(), four.events.size());
  int differing = 0;
  for (std::size_t r = 0; r < std::min(one.recording->rows(), four.recording->rows()); ++r) {
    const std::span<const double> a = one.recording->row(r);
    const std::span<const double> b = four.recording->row(r);
    for (std::size_t c = 0; c < a.size(); ++c)
      differing += std::bit_cast<std::uint64_t>(a[c]) != std::bit_cast<std::uint64_t>(b[c]);
  }
  return differing;
}

// Runs step their wheelsets one at a time or four side by side
// (Model::lane_width, by the processor); which must not show in any recorded
// value, to the last bit.
TEST(KernelGuard, EveryScenarioRecordsTheSameOneAtATimeOrFourSideBySide) {
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this processor has no AVX2: runs step one wheelset at a time";
  int scenarios = 0;
  for (const io::LibraryEntry& e : io::library_entries()) {
    if (e.kind == io::LibraryKind::preset || e.kind == io::LibraryKind::study) continue;
    SCOPED_TRACE(e.name);
    const Model m =
        io::load_scenario_file(std::filesystem::path(LABRADOR_SOURCE_DIR) / "scenarios" / std::string(e.path)).model;
    EXPECT_EQ(differing_one_at_a_time_or_four(m), 0);
    ++scenarios;
  }
  EXPECT_GE(scenarios, 20);
}

// The same where the lanes take their constants wheelset by wheelset: a
// vehicle with load transfer (its loads move), and batches of four that take
// wheelsets of two vehicles (a 3-wheelset vehicle first).
TEST(KernelGuard, LoadTransferAndMixedBatchesRecordTheSameOneAtATimeOrFourSideBySide) {
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this processor has no AVX2: runs step one wheelset at a time";
  const Model m = io::load_scenario_text(R"(name = "mixed batches"
[train]
[[train.vehicles]]
mass = "30 t"
wheelset_positions = [0, 2.6, 16]
wsp = { enabled = true }
[[train.vehicles]]
mass = "38.5 t"
load_transfer = { enabled = true }
wsp = { enabled = true }
sander = { wheelsets = [1] }
[environment]
initial_speed = "60 mph"
brake_demand = { demand = "12 %g" }
[[environment.adhesion]]
condition = "wet"
mu0 = 0.05
)",
                                         "mixed batches")
                      .model;
  ASSERT_EQ(m.wheelsets.size(), 7u);
  ASSERT_EQ(m.wheelset_batches.size(), 2u);
  EXPECT_FALSE(m.wheelset_batches[0].static_loads);
  EXPECT_FALSE(m.wheelset_batches[1].static_loads);
  EXPECT_EQ(differing_one_at_a_time_or_four(m), 0);
}

}  // namespace
}  // namespace labrador
