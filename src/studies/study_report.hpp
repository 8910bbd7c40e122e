// studies/study_report.hpp — report.html and its figures for a finished study.
//
// report.html is one self-contained file (inline CSS and SVG, no script, no
// network): what was run, the statistics of the main measures, the figures
// and the table of runs (varied keys and the main measures; every measure is
// in runs.csv and runs.h5). Each figure is also written on its own as
// figure-<name>.svg for papers (studies/report_svg.hpp). Figures:
//   stopping_distance_histogram, stopping_distance_cdf  every study, the
//       overrun limit dashed when given;
//   stopping_distance_against_<n>  grid and Monte Carlo, per numeric key n;
//   overrun_convergence  with overrun_limit: P(overrun) and its Wilson 95 %
//       interval against the number of runs;
//   tornado  one-at-a-time sensitivity: stopping distance at each key's low
//       and high; morris_mu_star for Morris: μ* of the stopping distance;
//   pareto_front  when the study has a Pareto front (pareto.csv): its first
//       two columns.
#pragma once

#include <string>
#include <vector>

#include "studies/study_run.hpp"

namespace labrador::studies {

struct ReportFigure {
  std::string name;     // written as figure-<name>.svg
  std::string caption;  // one sentence
  std::string svg;
};

// `pareto_csv`: the study's pareto.csv text, or empty.
std::vector<ReportFigure> report_figures(const StudySpec& spec, const StudyResults& r,
                                         const std::string& pareto_csv = {});

std::string report_html(const StudySpec& spec, const StudyResults& r, const std::vector<ReportFigure>& figures);

// The pieces every study's report.html is made of: text escaped for HTML;
// the page's head, style and title (<h1>); a figure with its caption.
std::string html_text(const std::string& s);
std::string report_head(const std::string& title);
std::string figure_html(const ReportFigure& f);

// A varied value as the report's table shows it: numbers to 5 significant
// figures, before their unit where they have one ("53.337 mph").
std::string shown_input(const io::Node& n);

}  // namespace labrador::studies
