// studies/wsp_test_report.hpp — what `labrador wsp-test` writes: wsp-test.csv
// (one row per case) and report.html, a one-page verdict then, per case, its
// representative run's speed (train and wheels), slip, valve state and
// brake-cylinder pressure against time (docs/wsp.md §4). Each figure is also
// written as figure-<name>.svg (studies/report_svg.hpp), named after its case:
// figure-<case>-speed, -slip, -valves, -pressure (with valves as fitted);
// figure-stopping_distance.
#pragma once

#include <string>
#include <vector>

#include "studies/study_report.hpp"
#include "studies/wsp_test_programme.hpp"

namespace labrador::studies {

// One row per case: its means over the valid runs, extremes over all runs,
// per wheelset the slide and damage indicators.
std::string wsp_test_csv(const WspTestResults& r);

// The stopping-distance figure, then each case's four.
std::vector<ReportFigure> wsp_test_figures(const WspTestResults& r);

// `title`: the scenario (and controller) the programme ran on.
std::string wsp_test_report_html(const std::string& title, const WspTestResults& r,
                                 const std::vector<ReportFigure>& figures);

}  // namespace labrador::studies
