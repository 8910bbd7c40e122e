// The WSP test programme (studies/wsp_test.hpp): its cases, the extension and
// Kwet computed from the runs as defined, and the criteria that fail a case.
#include "studies/wsp_test.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace labrador::studies {
namespace {

WspTestRun run_of(double distance, bool valid = true) {
  WspTestRun r;
  r.valid = valid;
  r.stopping_distance = distance;
  r.lowest_reservoir_pressure = std::nan("");
  return r;
}

TEST(WspTest, TheProgrammePairsEachLowAdhesionCaseWithTheDryStopAtItsSpeedAndDemand) {
  const std::vector<WspTestCase> cases = wsp_test_cases({}, 40.0);
  ASSERT_EQ(cases.size(), 16u);  // 2 speeds × 2 demands × (dry, constant, sudden change, patches)
  for (const WspTestCase& c : cases) {
    const WspTestCase& dry = cases[c.dry_case];
    EXPECT_EQ(dry.adhesion, WspTestAdhesion::dry) << c.name;
    EXPECT_EQ(dry.speed, c.speed) << c.name;
    EXPECT_EQ(dry.demand, c.demand) << c.name;
  }
  EXPECT_DOUBLE_EQ(cases.front().speed, 120.0 / 3.6);
  EXPECT_DOUBLE_EQ(cases.back().speed, 40.0);
}

TEST(WspTest, ExtensionAndKwetComeFromTheMeanOfTheValidRunsAsDefined) {
  const std::vector<WspTestCase> cases = wsp_test_cases({}, 40.0);
  std::vector<std::vector<WspTestRun>> runs(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (cases[i].adhesion == WspTestAdhesion::dry) {
      runs[i] = {run_of(500.0)};
    } else {
      // Valid runs of 600 and 700 m; a run that did not stop is left out of the mean.
      runs[i] = {run_of(600.0), run_of(700.0), run_of(5000.0, false)};
    }
  }
  const std::vector<WspTestCaseResult> r = wsp_test_results({}, cases, runs);
  const WspTestCaseResult& low = r[1];
  EXPECT_EQ(low.valid_runs, 2);
  EXPECT_DOUBLE_EQ(low.stopping_distance, 650.0);
  // 650 m against 500 m dry: +30 %; Kwet = 100/(100 + 30).
  EXPECT_DOUBLE_EQ(low.extension, 0.3);
  EXPECT_DOUBLE_EQ(low.kwet, 100.0 / 130.0);
  EXPECT_TRUE(low.passed);
  EXPECT_EQ(r[0].extension, 0.0);
}

TEST(WspTest, ALockedWheelATripAndTooLongAStopEachFailTheirCase) {
  const std::vector<WspTestCase> cases = wsp_test_cases({}, 40.0);
  std::vector<std::vector<WspTestRun>> runs(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) runs[i] = {run_of(500.0)};
  runs[1][0].longest_lock = 12.0;
  runs[2][0].safety_trips = 1;
  runs[3][0].stopping_distance = 900.0;  // +80 % over dry
  WspTestCriteria criteria;
  criteria.max_extension = 0.6;
  const std::vector<WspTestCaseResult> r = wsp_test_results(criteria, cases, runs);
  EXPECT_FALSE(r[1].passed);
  EXPECT_NE(r[1].failures.at(0).find("locked"), std::string::npos);
  EXPECT_FALSE(r[2].passed);
  EXPECT_NE(r[2].failures.at(0).find("safety-timer"), std::string::npos);
  EXPECT_FALSE(r[3].passed);
  EXPECT_NE(r[3].failures.at(0).find("extension"), std::string::npos);
  EXPECT_TRUE(r[5].passed);
}

TEST(WspTest, DrawsStayWithinTheTolerancesAreRepeatableAndDifferBetweenRuns) {
  const WspTestProgramme p;
  const WspTestCase c = wsp_test_cases(p, 40.0)[1];
  double lowest = 1.0;
  double highest = 0.0;
  for (int run = 0; run < 200; ++run) {
    const WspTestDraw d = wsp_test_draw(p, c, run, 4);
    EXPECT_LE(std::abs(d.low_mu0 / p.low_mu0 - 1.0), p.mu0_tolerance);
    ASSERT_EQ(d.diameter_errors.size(), 4u);
    for (const double e : d.diameter_errors) EXPECT_LE(std::abs(e), p.diameter_tolerance);
    lowest = std::min(lowest, d.low_mu0);
    highest = std::max(highest, d.low_mu0);
  }
  // Spread over most of the band, not stuck at one value.
  EXPECT_LT(lowest, p.low_mu0 * (1.0 - 0.8 * p.mu0_tolerance));
  EXPECT_GT(highest, p.low_mu0 * (1.0 + 0.8 * p.mu0_tolerance));
  EXPECT_EQ(wsp_test_draw(p, c, 3, 4).low_mu0, wsp_test_draw(p, c, 3, 4).low_mu0);
  EXPECT_TRUE(wsp_test_draw(p, wsp_test_cases(p, 40.0)[0], 0, 4).diameter_errors.empty());
}

}  // namespace
}  // namespace labrador::studies
