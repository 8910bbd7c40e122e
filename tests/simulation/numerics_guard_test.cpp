// The accuracy guard of the default numerics (docs/model.md §Numerics, "The
// accuracy guard"): every runnable scenario of scenarios/ (the benchmark
// stops among them) is run with `simulation.numerics = "fast"`, the default,
// and with "reference", and their summaries compared. A stop without WSP
// activity is a smooth function of the numerics: within 1e-6 relative. A stop
// with releases is not (each release is a threshold on a sampled slide, so a
// change far below any physical tolerance moves one by a sample and every
// later one with it): its distance within 0.1 %, its releases within 2 %, and
// its energy by sink, slide time and sand used within 1 % — of the
// reference's, or, where the reference numerics themselves move further when
// the initial speed is moved by k·1e-9 (k = ±1, ±2: a change no measurement
// could see), of the range those moved runs span. The 4-car EMU benchmark is
// such a stop: a 1e-9 move of its initial speed takes it from 1898.3 to
// 1901.7 m and moves its dynamic brake's energy by 3.6 %.
//
// Built twice: as part of test_simulation, and as test_numerics_guard_broken
// with LABRADOR_GUARD_FORCE_ERROR, which scales the default numerics' creep
// force by (1 + that) — what a kernel that got eqs. (8)–(10) wrong by that
// much would do — and must fail (WILL_FAIL, tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "io/scenario_library.hpp"
#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"
#include "simulation/summary.hpp"

namespace labrador {
namespace {

// What the guard compares of a stop.
struct Figures {
  double distance = 0.0;           // [m]
  double releases = 0.0;           // over all WSP channels
  std::array<double, 5> energy{};  // by sink, as energy_sinks names them [J]
  double initial_kinetic = 0.0;    // [J]
  double slide_time = 0.0;         // over the wheelsets [s]
  double sand_used = 0.0;          // [kg]
};

constexpr std::array<const char*, 5> energy_sinks = {"energy into friction brakes", "energy into dynamic brakes",
                                                     "energy into drag", "energy into gradient",
                                                     "energy into wheel-rail slip"};

Figures figures_of(Model m, Numerics numerics, double speed_factor = 1.0) {
  m.creepage_tolerance = creepage_tolerance(numerics);
  m.initial_speed *= speed_factor;
#ifdef LABRADOR_GUARD_FORCE_ERROR
  if (numerics != Numerics::reference) {
    for (WheelsetModel& w : m.wheelsets) w.polach.force *= 1.0 + LABRADOR_GUARD_FORCE_ERROR;
    m.wheelset_batches = wheelset_batches(m);
  }
#endif
  const RunResult r = run(m);
  const RunSummary s = summarise(m, r);
  Figures f;
  f.distance = s.stopping_distance;
  f.releases = s.wsp.cycles;
  f.energy = {s.energy.friction_brake, s.energy.dynamic_brake, s.energy.drag, s.energy.gradient,
              s.energy.wheel_rail_slip};
  f.initial_kinetic = s.energy.initial_kinetic;
  for (const WheelsetSummary& w : s.wheelsets) f.slide_time += w.slide_time;
  f.sand_used = s.sanding.sand_used;
  return f;
}

// A figure of a stop with WSP activity and what the default numerics' may
// differ by from the reference's: `tolerance` of the reference's magnitude,
// or of `floor` where that is larger (a sink of a few joules, the drag of a
// short stop or a level's gradient work, or a few slid milliseconds would
// otherwise turn rounding into percent).
struct Check {
  const char* what;
  double tolerance;
  double floor;
  double (*of)(const Figures&);
};

template <std::size_t k>
double energy_of(const Figures& f) {
  return f.energy[k];
}

std::vector<Check> wsp_checks(const Figures& reference) {
  const double energy_floor = 1e-3 * reference.initial_kinetic;
  return {{"stopping distance", 1e-3, 0.0, [](const Figures& f) { return f.distance; }},
          {"WSP releases", 0.02, 1.0, [](const Figures& f) { return f.releases; }},
          {"slide time", 0.01, 0.1, [](const Figures& f) { return f.slide_time; }},  // [s]: two samples at 20 Hz
          {"sand used", 0.01, 0.01, [](const Figures& f) { return f.sand_used; }},   // [kg]
          {energy_sinks[0], 0.01, energy_floor, energy_of<0>},
          {energy_sinks[1], 0.01, energy_floor, energy_of<1>},
          {energy_sinks[2], 0.01, energy_floor, energy_of<2>},
          {energy_sinks[3], 0.01, energy_floor, energy_of<3>},
          {energy_sinks[4], 0.01, energy_floor, energy_of<4>}};
}

// How far x lies outside [lo, hi], relative to the reference value r (or the floor).
double excess(double x, double lo, double hi, double r, double floor) {
  const double outside = x < lo ? lo - x : (x > hi ? x - hi : 0.0);
  return outside / std::max(std::fabs(r), floor);
}

constexpr double smooth_tolerance = 1e-6;  // stops without WSP activity
// The initial speed moved by k·1e-9, k = ±1, ±2: the reference numerics' own spread.
constexpr std::array<double, 4> speed_moves = {-2e-9, -1e-9, 1e-9, 2e-9};

TEST(NumericsGuard, EveryScenarioStopsWithinTheGuardOfTheReferenceNumerics) {
  int scenarios = 0;
  int with_wsp = 0;
  int widened = 0;
  std::printf("%-40s %13s %13s %9s %5s %5s %8s %8s %8s\n", "scenario", "reference [m]", "fast [m]", "distance", "rel.",
              "fast", "energy", "slide", "sand");
  for (const io::LibraryEntry& e : io::library_entries()) {
    if (e.kind == io::LibraryKind::preset || e.kind == io::LibraryKind::study) continue;
    SCOPED_TRACE(e.name);
    const Model m =
        io::load_scenario_file(std::filesystem::path(LABRADOR_SOURCE_DIR) / "scenarios" / std::string(e.path)).model;
    const Figures ref = figures_of(m, Numerics::reference);
    const Figures fast = figures_of(m, Numerics::fast);
    ++scenarios;
    const double distance = std::fabs(fast.distance - ref.distance) / ref.distance;
    const std::vector<Check> checks = wsp_checks(ref);
    // Each figure's difference from the reference alone, relative.
    std::vector<double> differs;
    for (const Check& c : checks) differs.push_back(excess(c.of(fast), c.of(ref), c.of(ref), c.of(ref), c.floor));
    const double energy = *std::max_element(differs.begin() + 4, differs.end());
    std::printf("%-40s %13.6f %13.6f %9.2e %5.0f %5.0f %8.1e %8.1e %8.1e\n", e.name.c_str(), ref.distance,
                fast.distance, distance, ref.releases, fast.releases, energy, differs[2], differs[3]);
    if (ref.releases == 0 && fast.releases == 0) {
      EXPECT_LE(distance, smooth_tolerance) << "a stop without WSP activity";
      continue;
    }
    ++with_wsp;
    bool beyond = false;
    for (std::size_t i = 0; i < checks.size(); ++i) beyond = beyond || differs[i] > checks[i].tolerance;
    // Only where the reference alone is too narrow: the range of its moved runs.
    std::vector<Figures> moved;
    if (beyond) {
      for (const double k : speed_moves) moved.push_back(figures_of(m, Numerics::reference, 1.0 + k));
      ++widened;
      std::printf("%-40s judged against the range of the reference with V0 moved by ±1e-9, ±2e-9\n", "");
    }
    for (const Check& c : checks) {
      const double r = c.of(ref);
      double lo = r;
      double hi = r;
      for (const Figures& f : moved) {
        lo = std::min(lo, c.of(f));
        hi = std::max(hi, c.of(f));
      }
      EXPECT_LE(excess(c.of(fast), lo, hi, r, c.floor), c.tolerance)
          << c.what << ": default " << c.of(fast) << ", reference " << r << " (moved: " << lo << " to " << hi << ")";
    }
  }
  std::printf("%d scenarios, %d with WSP activity, %d judged against their moved runs' range\n", scenarios, with_wsp,
              widened);
  EXPECT_GE(scenarios, 20);
  EXPECT_GE(with_wsp, 5);
  // The moved runs' range is for the odd chaotic stop, not the rule.
  EXPECT_LE(widened, 2);
}

// "reference" reproduces the figures of the releases before `numerics`, to
// the last bit: the default scenario's stop and two benchmark stops, as they
// were measured before the choice existed (docs/model.md §Numerics).
TEST(NumericsGuard, ReferenceNumericsKeepTheFiguresOfEarlierReleasesToTheBit) {
  struct Pinned {
    const char* file;
    double distance;
    int releases;
  };
  for (const Pinned& p :
       {Pinned{"default.toml", 1070.4582015570277, 119}, Pinned{"benchmark/stop-4car.toml", 1959.3154633584436, 1252},
        Pinned{"benchmark/stop-1car.toml", 1940.0364789968382, 283}}) {
    SCOPED_TRACE(p.file);
    Model m = io::load_scenario_file(std::filesystem::path(LABRADOR_SOURCE_DIR) / "scenarios" / p.file).model;
    m.creepage_tolerance = creepage_tolerance(Numerics::reference);
    const RunResult r = run(m, {false});
    EXPECT_EQ(stopping_distance(m, r), p.distance);
    int releases = 0;
    for (const WspState& w : r.final_state.wsp) releases += w.releases;
    EXPECT_EQ(releases, p.releases);
  }
}

}  // namespace
}  // namespace labrador
