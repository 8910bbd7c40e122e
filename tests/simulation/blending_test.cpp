// Dynamic brake and blending over a whole run (paper §2.6, §3.8).
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "io/embedded_files.hpp"
#include "support/recording.hpp"
#include "support/scenarios.hpp"
#include "vehicle/blending.hpp"

namespace labrador {
namespace {

using testing::value;
using testing::ws;

// The 4-car EMU preset on dry rail, no drag, with the given blending table.
std::string emu_dry(const std::string& blending) {
  return "name = \"emu\"\n[train]\npreset = \"emu4\"\ndavis = { A = 0, B = 0, C = 0 }\nblending = " + blending +
         "\n[environment]\ninitial_speed = \"100 mph\"\nbrake_demand = { demand = \"notch 3\" }\n"
         "[simulation]\noutput_interval = \"0.1 s\"\n";
}

double total(const Recorder& rec, std::size_t row, const std::string& signal, std::size_t n) {
  double sum = 0.0;
  for (std::size_t j = 1; j <= n; ++j) sum += value(rec, row, ws(j, signal));
  return sum;
}

TEST(Blending, EveryScopeAsksExactlyTheDemandOfTheBrakes) {
  for (const char* scope : {"wheelset", "vehicle", "train"}) {
    const auto s = testing::load(emu_dry(std::string("{ scope = \"") + scope + "\" }"));
    const Model& m = s.model;
    double brake_mass = 0.0;
    for (const VehicleModel& vm : m.vehicles) brake_mass += vm.brake_mass;
    const RunResult r = run(m);
    const Recorder& rec = *r.recording;
    for (std::size_t row = 1; row < rec.rows(); ++row) {
      const double asked = total(rec, row, "friction_brake_demand", 16) + total(rec, row, "dynamic_brake_demand", 16);
      ASSERT_NEAR(asked, value(rec, row, "brake_demand") * brake_mass, 1e-6 * asked) << scope;
    }
  }
}

TEST(Blending, TotalBrakeForceEqualsTheDemandWhileAdhesionSuffices) {
  const auto s = testing::load(emu_dry("{ scope = \"train\" }"));
  const RunResult r = run(s.model);
  const Recorder& rec = *r.recording;
  const double demand = 0.09 * standard_gravity;
  int steady = 0;
  for (std::size_t row = 1; row < rec.rows(); ++row) {
    // After the pneumatic build-up (≈ 3 τ + dead time), above the fade speed.
    const double v = value(rec, row, "speed");
    if (rec.time(row) < 3.0 || v < 5.0) continue;
    const double a = -value(rec, row, "acceleration");
    // While the dynamic share grows (v > S_base = 20 m/s) the friction brake
    // lags its falling demand and the train brakes slightly harder: by about
    // dF_dyn/dt × (dead time + release τ) ≈ 7 kN/s × 0.55 s ≈ 2.7 % near S_base…
    EXPECT_GE(a, demand * 0.998) << "t = " << rec.time(row);
    EXPECT_LE(a, demand * 1.03) << "t = " << rec.time(row);
    // …once the split is steady (S_fade < v < S_base, constant effort) the
    // force is exactly the demand.
    if (v < 19.0 && rec.time(row) > 10.0) {
      EXPECT_NEAR(a, demand, 0.002 * demand) << "t = " << rec.time(row);
      ++steady;
    }
  }
  EXPECT_GT(steady, 50);
  // Energy went to both brakes.
  EXPECT_GT(r.statistics.energy.work.dynamic_brake, 0.2 * r.statistics.energy.initial_kinetic);
  EXPECT_GT(r.statistics.energy.work.friction_brake, 0.2 * r.statistics.energy.initial_kinetic);
}

TEST(Blending, LocalSplitFollowsTheUsersCurveWhereTheEffortCurveAllows) {
  const std::string curve =
      "[{ speed = 0, dynamic_fraction = 0 }, { speed = \"36 km/h\", dynamic_fraction = 0.5 }, "
      "{ speed = \"144 km/h\", dynamic_fraction = 0.8 }]";
  const auto s = testing::load(emu_dry("{ scope = \"wheelset\", curve = " + curve + " }"));
  const Model& m = s.model;
  const RunResult r = run(m);
  const Recorder& rec = *r.recording;
  int checked = 0;
  for (std::size_t row = 1; row < rec.rows(); ++row) {
    const double v = value(rec, row, "veh1.reference_speed");
    const double fraction = blending_fraction(m.blending, v);
    // Wheelset 1 is motored; where the curve asks less than the effort allows,
    // the split is the curve's.
    const double dynamic = value(rec, row, ws(1, "dynamic_brake_demand"));
    const double friction = value(rec, row, ws(1, "friction_brake_demand"));
    const double allowed = 0.25 * 35000.0 * dynamic_brake_effort_fraction(m.vehicles[0].dynamic_brake, v);
    if (fraction * (dynamic + friction) >= allowed) continue;
    EXPECT_NEAR(dynamic / (dynamic + friction), fraction, 1e-9) << "v = " << v;
    ++checked;
  }
  EXPECT_GT(checked, 50);
  // The trailer (wheelsets 5–8) has no dynamic brake.
  for (std::size_t row = 0; row < rec.rows(); ++row) ASSERT_EQ(value(rec, row, ws(5, "dynamic_brake_demand")), 0.0);
}

TEST(Blending, TrainBlendingMakesTheMotorCarsCoverTheTrailer) {
  const auto s = testing::load(emu_dry("{ scope = \"train\" }"));
  const RunResult r = run(s.model);
  const Recorder& rec = *r.recording;
  // At 20–40 m/s the three motor cars' dynamic brakes give part of the
  // train's 9 %g (≈ 150 kN); the friction remainder is shared by mass, so the
  // trailer (vehicle 2, wheelsets 5–8) is asked for less than its own 9 %g share.
  int checked = 0;
  for (std::size_t row = 1; row < rec.rows(); ++row) {
    const double v = value(rec, row, "speed");
    if (v < 20.0 || v > 40.0) continue;
    const double trailer_friction = 4.0 * value(rec, row, ws(5, "friction_brake_demand"));
    EXPECT_LT(trailer_friction, value(rec, row, "brake_demand") * s.model.vehicles[1].brake_mass);
    ++checked;
  }
  EXPECT_GT(checked, 50);  // the speed band was crossed
}

TEST(DynamicBrake, IsolationOnExcessiveSlideLatchesUntilTheStop) {
  const auto s = testing::load(std::string(*io::find_embedded_file("library/emu4-low-adhesion-blending.toml")) +
                               "\n[simulation]\noutput_interval = \"10 ms\"\n");
  const RunResult r = run(s.model);
  const Recorder& rec = *r.recording;
  int isolated_wheelsets = 0;
  for (std::size_t j = 1; j <= 16; ++j) {
    bool isolated = false;
    for (std::size_t row = 0; row < rec.rows(); ++row) {
      const bool enabled = value(rec, row, ws(j, "dynamic_brake_enabled")) == 1.0;
      if (isolated) {
        ASSERT_FALSE(enabled) << "wheelset " << j << " re-enabled at t = " << rec.time(row);
        ASSERT_EQ(value(rec, row, ws(j, "dynamic_brake_torque")), 0.0);
      }
      if (row > 0 && !enabled && value(rec, row - 1, ws(j, "dynamic_brake_enabled")) == 1.0) isolated = true;
    }
    isolated_wheelsets += isolated;
  }
  EXPECT_GT(isolated_wheelsets, 0) << "low adhesion should isolate some dynamic brakes";
}

}  // namespace
}  // namespace labrador
