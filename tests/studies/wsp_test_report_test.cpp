// wsp-test's report (studies/wsp_test_report.hpp) and the SVG it draws its
// cases with (studies/report_svg.hpp: svg_lines, svg_states).
#include "studies/wsp_test_report.hpp"

#include <gtest/gtest.h>

#include "studies/report_svg.hpp"

namespace labrador::studies {
namespace {

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(WspTestReportSvg, StatesDrawOneBarPerSpellOfAStateAndNoneForTheFirst) {
  // Apply, dump for 2 samples, hold, apply: one dump bar (1 → 3 s) and one hold bar (3 → 4 s).
  const std::vector<double> t = {0, 1, 2, 3, 4, 5};
  const std::string svg = svg_states(t, {{"ws1", {0, 2, 2, 1, 0, 0}}}, {"apply", "hold", "dump"}, {"v", "t", ""});
  EXPECT_EQ(count(svg, "fill=\"#c0392b\""), 1u);  // dump: red
  EXPECT_EQ(count(svg, "fill=\"#f0a500\""), 1u);  // hold: amber
  EXPECT_NE(svg.find(">hold<"), std::string::npos);
  EXPECT_NE(svg.find(">dump<"), std::string::npos);
  EXPECT_EQ(svg.find(">apply<"), std::string::npos);  // the blank state needs no legend
  // Two states: the second is red (a release without valves).
  const std::string two = svg_states(t, {{"ws1", {0, 1, 1, 0, 0, 0}}}, {"apply", "release"}, {"v", "t", ""});
  EXPECT_EQ(count(two, "fill=\"#c0392b\""), 1u);
}

TEST(WspTestReportSvg, LinesNameEverySeriesAndWrapALongLegend) {
  const std::vector<double> t = {0, 1, 2};
  std::vector<Series> lines;
  for (int k = 0; k < 17; ++k) lines.push_back({"ws" + std::to_string(k + 1), {3.0, 2.0, 1.0}});
  const std::string svg = svg_lines(t, lines, {"Speed", "time [s]", "speed [km/h]"}, 0.0);
  EXPECT_EQ(count(svg, "<polyline"), 17u);
  for (const Series& s : lines) EXPECT_NE(svg.find(">" + s.label + "<"), std::string::npos) << s.label;
  // 17 entries do not fit one row of a 640 px figure: the legend's labels sit on two baselines.
  EXPECT_NE(svg.find("y=\"55.0\" font-size=\"11\">"), std::string::npos);
  EXPECT_NE(svg.find("y=\"70.0\" font-size=\"11\">"), std::string::npos);
}

// A programme of two cases (dry and low) with a trace each.
WspTestResults two_cases(bool valves) {
  WspTestResults r;
  r.valves = valves;
  r.wheelsets = 2;
  const std::vector<WspTestCase> all = wsp_test_cases({}, 40.0);
  for (std::size_t i = 0; i < 2; ++i) {
    WspTestCaseResult c;
    c.test_case = all[i];
    WspTestRun run;
    run.valid = true;
    run.stopping_distance = i == 0 ? 500.0 : 900.0;
    run.lowest_reservoir_pressure = 6e5;
    c.runs = {run};
    c.valid_runs = 1;
    c.stopping_distance = run.stopping_distance;
    if (i == 1) {
      c.extension = 0.8;
      c.kwet = kwet(0.8);
      c.passed = false;
      c.failures = {"extension over dry 80.0 % (limit 60.0 %)"};
    }
    r.cases.push_back(c);
    WspTestTrace t;
    t.time = {0.0, 1.0, 2.0};
    t.train_speed = {10.0, 5.0, 0.0};
    t.wheel_speed = t.slip = t.valve = t.cylinder_pressure = {{0, 0, 0}, {0, 0, 0}};
    r.traces.push_back(t);
  }
  r.runs = 2;
  r.passed = false;
  return r;
}

TEST(WspTestReport, EachCaseHasItsSpeedSlipValveAndPressureFiguresAfterTheVerdict) {
  const WspTestResults r = two_cases(true);
  const std::vector<ReportFigure> figures = wsp_test_figures(r);
  ASSERT_EQ(figures.size(), 1u + 2u * 4u);
  EXPECT_EQ(figures[0].name, "stopping_distance");
  EXPECT_EQ(figures[1].name, "120kmh-emergency-dry-speed");
  EXPECT_EQ(figures[8].name, "120kmh-emergency-low-pressure");
  const std::string html = wsp_test_report_html("class158", r, figures);
  EXPECT_NE(html.find("Verdict: FAIL"), std::string::npos);
  EXPECT_NE(html.find("1 of 2 cases passed"), std::string::npos);
  EXPECT_NE(html.find("120kmh-emergency-low: extension over dry 80.0 %"), std::string::npos);
  // The verdict comes first, then each case under its anchor with its figures.
  const std::size_t verdict = html.find("Verdict");
  const std::size_t dry = html.find("id=\"120kmh-emergency-dry\"");
  const std::size_t low = html.find("id=\"120kmh-emergency-low\"");
  ASSERT_NE(dry, std::string::npos);
  ASSERT_NE(low, std::string::npos);
  EXPECT_LT(verdict, dry);
  EXPECT_LT(dry, html.find("figure-120kmh-emergency-dry-valves.svg"));
  EXPECT_LT(html.find("figure-120kmh-emergency-dry-pressure.svg"), low);
  EXPECT_EQ(count(html, "<svg"), figures.size());
}

TEST(WspTestReport, WithoutValvesACaseShowsItsReleasesAndNoPressure) {
  const std::vector<ReportFigure> figures = wsp_test_figures(two_cases(false));
  ASSERT_EQ(figures.size(), 1u + 2u * 3u);
  for (const ReportFigure& f : figures) EXPECT_EQ(f.name.find("pressure"), std::string::npos) << f.name;
  EXPECT_NE(figures[3].svg.find(">release<"), std::string::npos);
}

TEST(WspTestReport, TheCsvHasOneRowPerCaseWithItsExtensionAndVerdict) {
  const std::string csv = wsp_test_csv(two_cases(true));
  EXPECT_EQ(count(csv, "\n"), 3u);
  EXPECT_NE(csv.find("ws2_austenitising_time_s,passed\n"), std::string::npos);
  EXPECT_NE(csv.find("120kmh-emergency-low,120,emergency,constant,1,1,900.000,80.000,0.5556,"), std::string::npos)
      << csv;
}

}  // namespace
}  // namespace labrador::studies
