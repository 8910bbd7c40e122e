#include "studies/study_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "studies/report_svg.hpp"
#include "studies/sensitivity.hpp"
#include "studies/study_statistics.hpp"

namespace labrador::studies {
namespace {

constexpr const char* stopping = "stopping_distance_m";

// The measures the report shows; the rest are in runs.csv and runs.h5.
constexpr const char* main_measures[] = {stopping,
                                         "stopping_time_s",
                                         "sanding.sand_used_kg",
                                         "wheelsets.max.longest_lock_s",
                                         "wheelsets.max.max_contact_temperature_K",
                                         "energy_J.wheel_rail_slip"};

}  // namespace

std::string html_text(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string report_head(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + html_text(title) +
         "</title>\n<style>body{font-family:Helvetica,Arial,sans-serif;max-width:1150px;margin:2em auto;color:#222}"
         "table{border-collapse:collapse;font-size:13px;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;"
         "text-align:right}th{background:#f0f4f8}td.t,th.t{text-align:left}figure{display:inline-block;margin:0.5em;"
         "vertical-align:top;width:540px}figure svg{width:100%;height:auto}figcaption{font-size:13px;color:#555}"
         ".scroll{max-height:480px;overflow:auto}</style></head><body>\n<h1>" +
         html_text(title) + "</h1>\n";
}

std::string figure_html(const ReportFigure& f) {
  return "<figure>" + f.svg + "<figcaption>" + html_text(f.caption) + " (<code>figure-" + f.name +
         ".svg</code>)</figcaption></figure>\n";
}

namespace {

std::string cell(double x) { return std::isfinite(x) ? fmt::format("{:.4g}", x) : ""; }

std::vector<double> column(const StudyResults& r, const std::string& measure) {
  const std::size_t k = r.kept_index(measure);
  return k < r.kept.size() ? r.column(k) : std::vector<double>{};
}

// A varied value as a number, if it is one ("45 mph" is 45), else NaN.
double input_number(const io::Node& n) {
  if (n.kind == io::Node::Kind::floating) return n.floating;
  if (n.kind == io::Node::Kind::integer) return static_cast<double>(n.integer);
  if (n.kind == io::Node::Kind::string) {
    std::istringstream in(n.string);
    double x = 0;
    if (in >> x) return x;
  }
  return std::nan("");
}

// The first two numeric columns of a CSV table with a header, and their names.
std::optional<ReportFigure> pareto_figure(const std::string& csv) {
  std::istringstream in(csv);
  std::string header;
  if (!std::getline(in, header)) return std::nullopt;
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
  if (names.size() < 2) return std::nullopt;
  std::vector<double> x, y;
  for (std::string line; std::getline(in, line);) {
    std::stringstream ls(line);
    std::string a, b;
    std::getline(ls, a, ',');
    std::getline(ls, b, ',');
    x.push_back(std::strtod(a.c_str(), nullptr));
    y.push_back(std::strtod(b.c_str(), nullptr));
  }
  return ReportFigure{"pareto_front",
                      "The Pareto front of the optimisation: " + names[0] + " against " + names[1] + ".",
                      svg_scatter(x, y, {"Pareto front", names[0], names[1]})};
}

}  // namespace

// A varied value as the report shows it: a number, alone or before its unit,
// to 5 significant figures ("53.337 mph", not the draw's 53.33700983035423);
// runs.csv keeps the exact value the run used.
std::string shown_input(const io::Node& n) {
  const double x = input_number(n);
  if (!std::isfinite(x) || n.kind == io::Node::Kind::integer) return input_text(n);
  if (n.kind == io::Node::Kind::floating) return fmt::format("{:.5g}", x);
  const std::size_t space = n.string.find(' ');
  if (space == std::string::npos) return input_text(n);
  return fmt::format("{:.5g}{}", x, n.string.substr(space));
}

std::vector<ReportFigure> report_figures(const StudySpec& spec, const StudyResults& r, const std::string& pareto_csv) {
  std::vector<ReportFigure> out;
  const std::vector<double> d = column(r, stopping);
  const std::string limit =
      spec.overrun_limit ? fmt::format("; dashed: the overrun limit, {:g} m", *spec.overrun_limit) : "";
  out.push_back({"stopping_distance_histogram", "Stopping distance of the runs" + limit + ".",
                 svg_histogram(d, std::clamp<std::size_t>(r.size() / 5, 5, 40),
                               {"Stopping distance", "stopping distance [m]", "runs"}, spec.overrun_limit)});
  out.push_back({"stopping_distance_cdf", "Cumulative distribution of the stopping distance" + limit + ".",
                 svg_cdf(d, {"Stopping distance: cumulative distribution", "stopping distance [m]", "fraction of runs"},
                         spec.overrun_limit)});
  if (spec.kind != StudyKind::sensitivity) {
    for (std::size_t j = 0; j < spec.variables.size(); ++j) {
      std::vector<double> x;
      for (std::size_t i = 0; i < r.size(); ++i) x.push_back(input_number(r.inputs_of(i)[j]));
      if (std::none_of(x.begin(), x.end(), [](double e) { return std::isfinite(e); })) continue;
      const std::string& key = spec.variables[j].key;
      const std::string unit = spec.variables[j].unit.empty() ? "" : " [" + spec.variables[j].unit + "]";
      out.push_back({"stopping_distance_against_" + std::to_string(j + 1), "Stopping distance against " + key + ".",
                     svg_scatter(x, d, {"Stopping distance against " + key, key + unit, "stopping distance [m]"})});
    }
  }
  if (spec.overrun_limit) {
    std::vector<bool> exceeds;
    for (const double x : d) exceeds.push_back(x > *spec.overrun_limit);
    std::vector<double> n, p, lo, hi;
    for (const Proportion& q : convergence(exceeds)) {
      n.push_back(static_cast<double>(q.trials));
      p.push_back(q.estimate);
      lo.push_back(q.lower);
      hi.push_back(q.upper);
    }
    out.push_back({"overrun_convergence",
                   fmt::format("P(stopping distance > {:g} m) and its Wilson 95 % interval as runs are added.",
                               *spec.overrun_limit),
                   svg_band(n, p, lo, hi, {"Convergence of the overrun probability", "runs", "P(overrun)"})});
  }
  if (spec.kind == StudyKind::sensitivity) {
    const SensitivityDesign design = sensitivity_design(spec);
    std::vector<Bar> bars;
    if (spec.method == SensitivityMethod::one_at_a_time) {
      const std::vector<TornadoBar> t = tornado(design, d);
      for (std::size_t j = 0; j < t.size(); ++j) bars.push_back({spec.variables[j].key, t[j].low, t[j].high});
      std::stable_sort(bars.begin(), bars.end(),
                       [](const Bar& a, const Bar& b) { return std::abs(a.high - a.low) > std::abs(b.high - b.low); });
      out.push_back({"tornado",
                     "Stopping distance with each key alone at its low and its high, the others at the base.",
                     svg_tornado(bars, d.empty() ? 0.0 : d[0],
                                 {"Tornado: stopping distance", "stopping distance [m]", ""}, true)});
    } else {
      const std::vector<ElementaryEffects> e = morris_effects(design, d);
      for (std::size_t j = 0; j < e.size(); ++j) bars.push_back({spec.variables[j].key, 0.0, e[j].mu_star});
      std::stable_sort(bars.begin(), bars.end(), [](const Bar& a, const Bar& b) { return a.high > b.high; });
      out.push_back(
          {"morris_mu_star", "Morris μ* of the stopping distance: the mean absolute change over each key's range.",
           svg_tornado(bars, 0.0, {"Morris μ*: stopping distance", "μ* [m per low-to-high range]", ""}, false)});
    }
  }
  if (!pareto_csv.empty()) {
    if (std::optional<ReportFigure> f = pareto_figure(pareto_csv)) out.push_back(std::move(*f));
  }
  return out;
}

std::string report_html(const StudySpec& spec, const StudyResults& r, const std::vector<ReportFigure>& figures) {
  std::string out = report_head(spec.name.empty() ? "labrador study" : spec.name);
  const char* kind = spec.kind == StudyKind::grid          ? "grid"
                     : spec.kind == StudyKind::monte_carlo ? "Monte Carlo"
                                                           : "sensitivity";
  out += fmt::format("<p>A {} study of {} runs on the base scenario <code>{}</code>; varied: ", kind, r.size(),
                     html_text(spec.base));
  for (std::size_t j = 0; j < spec.variables.size(); ++j)
    out += (j ? ", <code>" : "<code>") + html_text(spec.variables[j].key) + "</code>";
  out +=
      ". Every measure of every run is in <code>runs.csv</code> and <code>runs.h5</code>; the figures are also "
      "SVG files, <code>figure-*.svg</code>.</p>\n<h2>Statistics</h2>\n<table><tr><th "
      "class=\"t\">measure</th><th>count</th>"
      "<th>mean</th><th>standard deviation</th><th>p5</th><th>p50</th><th>p95</th><th>p99</th></tr>\n";
  for (const char* m : main_measures) {
    const std::vector<double> c = column(r, m);
    if (c.empty()) continue;
    const MeasureStatistics s = measure_statistics(c);
    out += fmt::format("<tr><td class=\"t\">{}</td><td>{}</td>", m, s.count);
    for (const double x : {s.mean, s.standard_deviation, s.p5, s.p50, s.p95, s.p99}) out += "<td>" + cell(x) + "</td>";
    out += "</tr>\n";
  }
  out += "</table>\n";
  if (spec.overrun_limit) {
    std::vector<bool> exceeds;
    for (const double x : column(r, stopping)) exceeds.push_back(x > *spec.overrun_limit);
    const Proportion p = convergence(exceeds).back();
    out += fmt::format(
        "<p><b>P(stopping distance &gt; {:g} m) = {:.3f}</b> ({} of {} runs), Wilson 95 % interval "
        "{:.3f}–{:.3f}.</p>\n",
        *spec.overrun_limit, p.estimate, p.successes, p.trials, p.lower, p.upper);
  }
  out += "<h2>Figures</h2>\n";
  for (const ReportFigure& f : figures) out += figure_html(f);
  out += "<h2>Runs</h2>\n<div class=\"scroll\"><table><tr><th>run</th>";
  for (const StudyVariable& v : spec.variables) out += "<th class=\"t\">" + html_text(v.key) + "</th>";
  out += "<th class=\"t\">end</th>";
  for (const char* m : main_measures) out += std::string("<th>") + m + "</th>";
  out += "</tr>\n";
  std::vector<std::vector<double>> shown;
  for (const char* m : main_measures) shown.push_back(column(r, m));
  constexpr std::size_t max_rows = 2000;
  for (std::size_t i = 0; i < std::min(max_rows, r.size()); ++i) {
    out += fmt::format("<tr><td>{}</td>", i + 1);
    for (const io::Node& x : r.inputs_of(i)) out += "<td class=\"t\">" + html_text(shown_input(x)) + "</td>";
    out += std::string("<td class=\"t\">") + end_reason_name(r.ends[i]) + "</td>";
    for (const std::vector<double>& c : shown) out += "<td>" + (c.empty() ? std::string() : cell(c[i])) + "</td>";
    out += "</tr>\n";
  }
  out += "</table></div>\n";
  if (r.size() > max_rows)
    out += fmt::format("<p>The first {} runs of {}; all are in runs.csv.</p>\n", max_rows, r.size());
  return out + "</body></html>\n";
}

}  // namespace labrador::studies
