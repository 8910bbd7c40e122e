// The runs of the WSP test programme (studies/wsp_test_programme.hpp): every
// run numbered, the same bits on one thread and two and through the MPI
// wire format, and each case's first run traced with what its wheels did.
#include "studies/wsp_test_programme.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "io/embedded_files.hpp"

namespace labrador::studies {
namespace {

// The Class 158 2-car of the library with valves as fitted, 2 runs per low-adhesion case.
struct Programme {
  Programme(bool valves = true) {
    spec.programme.runs = 2;
    text = std::string(*io::find_embedded_file("library/class158-low-adhesion-wsp.toml"));
    if (valves) {
      const std::string wsp = "all_vehicles.wsp = { enabled = true }";
      text.replace(text.find(wsp), wsp.size(),
                   "all_vehicles.wsp = { enabled = true, controller = \"slip_deceleration\", "
                   "valves = { enabled = true } }");
    }
    plan = plan_wsp_test(spec, load({}));
  }
  io::LoadedScenario load(const std::vector<io::Assignment>& edits) const {
    return io::load_scenario_text(text, "class158.toml", edits);
  }
  WspTestLoader loader() const {
    return [this](const std::vector<io::Assignment>& e) { return load(e); };
  }
  WspTestSpec spec;
  std::string text;
  WspTestPlan plan;
};

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(WspTestProgramme, ThePlanNumbersOneDryRunAndTheDrawnRunsOfEveryCase) {
  const Programme p;
  ASSERT_EQ(p.plan.cases.size(), 16u);
  EXPECT_EQ(p.plan.case_of.size(), 4u + 12u * 2u);
  EXPECT_EQ(p.plan.wheelsets, 8u);
  EXPECT_EQ(p.plan.wheelsets_per_vehicle, 4u);
  EXPECT_TRUE(p.plan.valves);
  std::vector<int> first_runs(p.plan.cases.size(), 0);
  for (std::size_t i = 0; i < p.plan.case_of.size(); ++i) {
    if (p.plan.run_in_case[i] == 0) ++first_runs[p.plan.case_of[i]];
  }
  for (const int n : first_runs) EXPECT_EQ(n, 1);
}

TEST(WspTestProgramme, OneThreadAndTwoGiveTheSameBitsAndOnlyFirstRunsAreTraced) {
  const Programme p;
  const std::vector<WspTestOutcome> one = run_wsp_test(p.plan, p.loader(), 1);
  const std::vector<WspTestOutcome> two = run_wsp_test(p.plan, p.loader(), 2);
  ASSERT_EQ(one.size(), p.plan.case_of.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_TRUE(same_bits(pack_outcome(one[i]), pack_outcome(two[i]))) << "run " << i;
    EXPECT_EQ(one[i].trace.has_value(), p.plan.run_in_case[i] == 0) << "run " << i;
  }
  // A run alone, as an MPI rank runs it, is the same run.
  const std::size_t last = one.size() - 1;
  EXPECT_TRUE(same_bits(pack_outcome(run_wsp_test_one(p.plan, p.loader(), last)), pack_outcome(one[last])));
}

TEST(WspTestProgramme, AnOutcomeComesBackFromItsWireFormatBitForBit) {
  const Programme p;
  const WspTestOutcome o = run_wsp_test_one(p.plan, p.loader(), 1);  // the first low-adhesion run: traced
  ASSERT_TRUE(o.trace);
  const std::vector<double> wire = pack_outcome(o);
  const WspTestOutcome back = unpack_outcome(wire);
  EXPECT_TRUE(same_bits(pack_outcome(back), wire));
  EXPECT_EQ(back.run.valid, o.run.valid);
  EXPECT_EQ(back.run.slide_energy, o.run.slide_energy);
  ASSERT_TRUE(back.trace);
  EXPECT_EQ(back.trace->valve, o.trace->valve);
  EXPECT_EQ(back.trace->cylinder_pressure, o.trace->cylinder_pressure);
  WspTestOutcome untraced = o;
  untraced.trace.reset();
  EXPECT_FALSE(unpack_outcome(pack_outcome(untraced)).trace);
}

// The largest shortfall of any wheel's speed below the train's over a trace [m/s].
double largest_shortfall(const WspTestTrace& t) {
  double worst = 0.0;
  for (const std::vector<double>& w : t.wheel_speed) {
    for (std::size_t k = 0; k < t.time.size(); ++k) worst = std::max(worst, t.train_speed[k] - w[k]);
  }
  return worst;
}

TEST(WspTestProgramme, TracesShowRollingWheelsOnDryRailAndSlidingDumpedWheelsOnLowAdhesion) {
  const Programme p;
  const WspTestResults r = wsp_test_results(p.plan, run_wsp_test(p.plan, p.loader(), 2));
  ASSERT_EQ(r.traces.size(), 16u);
  const WspTestTrace& dry = r.traces[0];
  const WspTestTrace& low = r.traces[1];
  ASSERT_EQ(p.plan.cases[1].adhesion, WspTestAdhesion::constant);
  for (const WspTestTrace* t : {&dry, &low}) {
    ASSERT_GT(t->time.size(), 100u);
    ASSERT_EQ(t->wheel_speed.size(), 8u);
    EXPECT_NEAR(t->train_speed.front(), 120.0 / 3.6, 1e-9);
    EXPECT_LT(t->train_speed.back(), 0.05);
    for (const auto* per_wheelset : {&t->wheel_speed, &t->slip, &t->valve, &t->cylinder_pressure}) {
      for (const std::vector<double>& v : *per_wheelset) EXPECT_EQ(v.size(), t->time.size());
    }
  }
  // Dry: every wheel within 1 % of the train (θ̇R, the radius right); the cylinders reach a working pressure.
  EXPECT_LT(largest_shortfall(dry), 0.01 * 120.0 / 3.6);
  EXPECT_GT(*std::max_element(dry.cylinder_pressure[0].begin(), dry.cylinder_pressure[0].end()), 1e5);
  // Low adhesion: wheels slide by metres per second, and the valves dump (2) on every channel's wheelsets.
  EXPECT_GT(largest_shortfall(low), 2.0);
  for (const std::vector<double>& v : low.valve) EXPECT_NE(std::find(v.begin(), v.end(), 2.0), v.end());
  double slip = 0.0;
  for (const std::vector<double>& s : low.slip) slip = std::max(slip, *std::max_element(s.begin(), s.end()));
  EXPECT_GT(slip, 0.05);
}

TEST(WspTestProgramme, WithoutValvesTheTraceGivesTheChannelsReleaseAndNoPressure) {
  const Programme p(false);
  EXPECT_FALSE(p.plan.valves);
  const WspTestOutcome o = run_wsp_test_one(p.plan, p.loader(), 1);
  ASSERT_TRUE(o.trace);
  bool released = false;
  for (const std::vector<double>& v : o.trace->valve) {
    for (const double x : v) {
      EXPECT_TRUE(x == 0.0 || x == 1.0) << x;
      released = released || x == 1.0;
    }
  }
  EXPECT_TRUE(released);
  for (const std::vector<double>& v : o.trace->cylinder_pressure) {
    EXPECT_EQ(*std::max_element(v.begin(), v.end()), 0.0);
  }
}

}  // namespace
}  // namespace labrador::studies
