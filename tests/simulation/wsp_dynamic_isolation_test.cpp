// A motored wheelset whose friction brake its WSP has vented, sliding on
// under its dynamic brake alone: with valves as fitted the channel isolates
// the dynamic brake after dynamic_isolation_time (wheelset/wsp_valves.hpp),
// so the wheel recovers instead of dumping until the safety timer re-applies
// the friction brake and locks it (docs/wsp.md §2). The Class 387 runs of
// `labrador wsp-test` that did so before are the evidence.
#include <gtest/gtest.h>

#include "io/embedded_files.hpp"
#include "io/scenario_loader.hpp"
#include "simulation/summary.hpp"
#include "studies/wsp_test.hpp"

namespace labrador {
namespace {

// Class 387 4-car from 110 mph, slip_deceleration with valves as fitted.
std::string class387(const std::string& valves) {
  return "name = \"Class 387\"\n[train]\npreset = \"class387\"\nall_vehicles.wsp = { enabled = true, controller = "
         "\"slip_deceleration\", valves = { enabled = true" +
         valves + " } }\n[environment]\ninitial_speed = \"110 mph\"\nbrake_demand = { demand = \"emergency\" }\n";
}

struct Worst {
  int trips = 0;
  double lock = 0.0;
};

// The worst of the five drawn runs of wsp-test's constant low-adhesion emergency stop at 120 km/h.
Worst low_adhesion_runs(const std::string& valves) {
  const studies::WspTestProgramme programme;
  const studies::WspTestCase low = studies::wsp_test_cases(programme, 110 * 0.44704)[1];
  EXPECT_EQ(low.name, "120kmh-emergency-low");
  Worst w;
  for (int k = 0; k < programme.runs; ++k) {
    const io::LoadedScenario s =
        io::load_scenario_text(class387(valves), "class387.toml", studies::wsp_test_edits(programme, low, k, 4));
    const RunSummary r = summarise(s.model, run(s.model));
    for (const ChannelSummary& c : r.wsp.channels) w.trips += static_cast<int>(c.safety_trips.value_or(0.0));
    for (const WheelsetSummary& ws : r.wheelsets) w.lock = std::max(w.lock, ws.longest_lock);
  }
  return w;
}

TEST(WspDynamicIsolation, AVentedMotoredWheelHasItsDynamicBrakeIsolatedAndRecovers) {
  const Worst isolated = low_adhesion_runs("");
  EXPECT_EQ(isolated.trips, 0);
  EXPECT_LT(isolated.lock, 1.0);
}

TEST(WspDynamicIsolation, WithoutItTheDumpRunsOnToTheSafetyTimerAndTheWheelLocks) {
  // Isolation only just before the 7 s safety timer: the dynamic brake keeps the wheel sliding.
  const Worst late = low_adhesion_runs(", dynamic_isolation_time = \"6.99 s\"");
  EXPECT_GT(late.trips, 0);
  EXPECT_GT(late.lock, 5.0);
}

}  // namespace
}  // namespace labrador
