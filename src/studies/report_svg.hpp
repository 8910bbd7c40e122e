// studies/report_svg.hpp — the figures of a study's report as SVG.
//
// Small, dependency-free, deterministic SVG 1.1 (the same data give the same
// bytes): each figure is a self-contained <svg> with its own axes, usable in
// a paper as it is and inlined in report.html (studies/study_report.hpp).
// Axes get 4–8 "nice" ticks (1, 2 or 5 × 10^n); text is escaped.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace labrador::studies {

struct Axes {
  std::string title;
  std::string x_label;
  std::string y_label;
};

// Counts of `values` (NaN left out) in `bins` equal bins; a dashed line at `marker`.
std::string svg_histogram(const std::vector<double>& values, std::size_t bins, const Axes& axes,
                          std::optional<double> marker = std::nullopt);

// The empirical cumulative distribution of `values`; a dashed line at `marker`.
std::string svg_cdf(const std::vector<double>& values, const Axes& axes, std::optional<double> marker = std::nullopt);

// Several empirical cumulative distributions overlaid, told apart by colour
// and named in a legend; a dashed line at `marker`.
struct Series {
  std::string label;
  std::vector<double> values;
};
std::string svg_cdfs(const std::vector<Series>& series, const Axes& axes, std::optional<double> marker = std::nullopt);

// One row per label, in the order given: an estimate (a dot, or with `bars`
// a bar from `reference`) and its interval [low, high] as whiskers, across a
// line at `reference` (0 for differences).
struct Interval {
  std::string label;
  double estimate = 0.0;
  double low = 0.0;
  double high = 0.0;
};
std::string svg_intervals(const std::vector<Interval>& rows, double reference, const Axes& axes, bool bars);

// One horizontal bar per label from `low` to `high` across a line at `base`,
// in the order given (sort them first); with `legend`, low and high named.
struct Bar {
  std::string label;
  double low = 0.0;
  double high = 0.0;
};
std::string svg_tornado(const std::vector<Bar>& bars, double base, const Axes& axes, bool legend);

// A line y(x) in a shaded band [lower, upper] (a convergence with its interval).
std::string svg_band(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& lower,
                     const std::vector<double>& upper, const Axes& axes);

// Lines y_k(x) over one x (time series), told apart by colour and named in
// a legend along the top of the frame; `y_floor`, if given, is the y axis'
// bottom (0 for speeds and pressures) unless the data go clearly below it.
std::string svg_lines(const std::vector<double>& x, const std::vector<Series>& lines, const Axes& axes,
                      std::optional<double> y_floor = std::nullopt);

// One strip per row of `rows` (top to bottom in the order given), coloured
// along x by its integer state (values[i] rounded, 0 ≤ state < states.size()),
// state 0 left blank; the states named in a legend.
std::string svg_states(const std::vector<double>& x, const std::vector<Series>& rows,
                       const std::vector<std::string>& states, const Axes& axes);

// Points (x, y), NaN left out.
std::string svg_scatter(const std::vector<double>& x, const std::vector<double>& y, const Axes& axes);

}  // namespace labrador::studies
