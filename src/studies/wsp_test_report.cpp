#include "studies/wsp_test_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "studies/report_svg.hpp"

namespace labrador::studies {
namespace {

std::string num(double x, const char* format = "%.6g") {
  if (std::isnan(x)) return "";
  char text[48];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

double mean(const std::vector<double>& x) {
  double s = 0.0;
  for (const double v : x) s += v;
  return x.empty() ? std::nan("") : s / static_cast<double>(x.size());
}

// Over the valid runs of a case: the mean of `f`.
template <class F>
double over_runs(const WspTestCaseResult& r, F f) {
  std::vector<double> x;
  for (const auto& run : r.runs) {
    if (run.valid) x.push_back(f(run));
  }
  return mean(x);
}

// Over all runs of a case: the largest `f` (NaN where no run has one).
template <class F>
double largest(const WspTestCaseResult& r, F f) {
  double m = std::nan("");
  for (const auto& run : r.runs) {
    const double v = f(run);
    if (!std::isnan(v)) m = std::isnan(m) ? v : std::max(m, v);
  }
  return m;
}

double lowest_reservoir(const WspTestCaseResult& r) {
  return -largest(r, [](const WspTestRun& x) { return -x.lowest_reservoir_pressure; });
}

constexpr const char* rail_names[] = {"dry", "constant", "sudden_change", "patches"};

// A per-wheelset series of a trace, scaled, as labelled lines.
std::vector<Series> per_wheelset(const std::vector<std::vector<double>>& v, double scale) {
  std::vector<Series> s;
  for (std::size_t j = 0; j < v.size(); ++j) {
    Series line{"ws" + std::to_string(j + 1), v[j]};
    for (double& x : line.values) x *= scale;
    s.push_back(std::move(line));
  }
  return s;
}

// The figures of a case's representative run (its pressures only with valves as fitted).
void case_figures(const WspTestCaseResult& c, const WspTestTrace& t, bool valves, std::vector<ReportFigure>& out) {
  const std::string& name = c.test_case.name;
  const std::string run = name + ", its first run";
  std::vector<Series> speed = per_wheelset(t.wheel_speed, 3.6);
  speed.insert(speed.begin(), Series{"train", t.train_speed});
  for (double& x : speed.front().values) x *= 3.6;
  out.push_back({name + "-speed", "Train and wheel speeds of " + run,
                 svg_lines(t.time, speed, {"Speed: " + name, "time [s]", "speed [km/h]"}, 0.0)});
  out.push_back({name + "-slip", "Wheel slip (creepage) of each wheelset of " + run,
                 svg_lines(t.time, per_wheelset(t.slip, 100.0), {"Slip: " + name, "time [s]", "slip [%]"}, 0.0)});
  if (!valves) {
    out.push_back({name + "-valves", "WSP release of each wheelset's channel (no valves fitted) of " + run,
                   svg_states(t.time, per_wheelset(t.valve, 1.0), {"apply", "release"},
                              {"WSP release: " + name, "time [s]", ""})});
    return;
  }
  out.push_back(
      {name + "-valves", "WSP valve state of each wheelset's channel of " + run,
       svg_states(t.time, per_wheelset(t.valve, 1.0), {"apply", "hold", "dump"}, {"Valves: " + name, "time [s]", ""})});
  out.push_back({name + "-pressure", "Brake-cylinder pressure of each wheelset of " + run,
                 svg_lines(t.time, per_wheelset(t.cylinder_pressure, 1e-5),
                           {"Brake cylinder: " + name, "time [s]", "pressure [bar]"}, 0.0)});
}

std::string cell(const std::string& text) { return "<td>" + html_text(text) + "</td>"; }

}  // namespace

std::string wsp_test_csv(const WspTestResults& results) {
  const std::size_t wheelsets = results.wheelsets;
  std::ostringstream out;
  out << "case,speed_kmh,demand,adhesion,runs,valid_runs,stopping_distance_m,extension_pct,kwet,"
         "adhesion_utilisation,max_slip,longest_release_s,longest_lock_s,safety_trips,air_used_m3,"
         "lowest_reservoir_bar";
  for (const char* m : {"slide_time_s", "slide_distance_m", "slide_energy_kJ", "austenitising_time_s"}) {
    for (std::size_t j = 0; j < wheelsets; ++j) out << ",ws" << j + 1 << "_" << m;
  }
  out << ",passed\n";
  for (const WspTestCaseResult& r : results.cases) {
    const auto& c = r.test_case;
    out << c.name << "," << num(c.speed * 3.6) << "," << c.demand << "," << rail_names[static_cast<int>(c.adhesion)]
        << "," << r.runs.size() << "," << r.valid_runs << "," << num(r.stopping_distance, "%.3f") << ","
        << num(100.0 * r.extension, "%.3f") << "," << num(r.kwet, "%.4f") << ","
        << num(over_runs(r, [](const WspTestRun& x) { return x.adhesion_utilisation; }), "%.4f") << ","
        << num(largest(r, [](const WspTestRun& x) { return x.max_slip; }), "%.4f") << ","
        << num(largest(r, [](const WspTestRun& x) { return x.longest_release; }), "%.2f") << ","
        << num(largest(r, [](const WspTestRun& x) { return x.longest_lock; }), "%.2f") << ","
        << num(largest(r, [](const WspTestRun& x) { return static_cast<double>(x.safety_trips); })) << ","
        << num(over_runs(r, [](const WspTestRun& x) { return x.air_used; }), "%.4f") << ","
        << num(lowest_reservoir(r) / 1e5, "%.3f");
    const auto per_wheelset_mean = [&](std::vector<double> WspTestRun::*field, double scale) {
      for (std::size_t j = 0; j < wheelsets; ++j) {
        const double m = over_runs(r, [&](const WspTestRun& x) { return j < (x.*field).size() ? (x.*field)[j] : 0.0; });
        out << "," << num(m * scale, "%.4g");
      }
    };
    per_wheelset_mean(&WspTestRun::slide_time, 1.0);
    per_wheelset_mean(&WspTestRun::slide_distance, 1.0);
    per_wheelset_mean(&WspTestRun::slide_energy, 1e-3);
    per_wheelset_mean(&WspTestRun::austenitising_time, 1.0);
    out << "," << (r.passed ? "yes" : "no") << "\n";
  }
  return out.str();
}

std::vector<ReportFigure> wsp_test_figures(const WspTestResults& r) {
  std::vector<ReportFigure> figures;
  std::vector<Interval> rows;
  for (const WspTestCaseResult& c : r.cases) {
    if (std::isnan(c.stopping_distance)) continue;
    double low = c.stopping_distance;
    double high = c.stopping_distance;
    for (const WspTestRun& run : c.runs) {
      if (!run.valid) continue;
      low = std::min(low, run.stopping_distance);
      high = std::max(high, run.stopping_distance);
    }
    rows.push_back({c.test_case.name, c.stopping_distance, low, high});
  }
  figures.push_back({"stopping_distance", "Mean stopping distance of each case, range of its valid runs",
                     svg_intervals(rows, 0.0, {"Stopping distance per case", "stopping distance [m]", ""}, true)});
  for (std::size_t i = 0; i < r.cases.size(); ++i) {
    if (i < r.traces.size() && !r.traces[i].time.empty()) case_figures(r.cases[i], r.traces[i], r.valves, figures);
  }
  return figures;
}

std::string wsp_test_report_html(const std::string& title, const WspTestResults& r,
                                 const std::vector<ReportFigure>& figures) {
  std::string html = report_head("WSP test programme (EN 15595) — " + title);
  int passed = 0;
  for (const WspTestCaseResult& c : r.cases) passed += c.passed ? 1 : 0;
  html += std::string("<h2>Verdict: ") + (r.passed ? "PASS" : "FAIL") + "</h2>\n<p>" + std::to_string(passed) + " of " +
          std::to_string(r.cases.size()) + " cases passed, " + std::to_string(r.runs) +
          " runs (docs/wsp.md §4 gives the programme and its criteria).</p>\n<ul>\n";
  for (const WspTestCaseResult& c : r.cases) {
    for (const std::string& f : c.failures) html += "<li>" + html_text(c.test_case.name + ": " + f) + "</li>\n";
  }
  html +=
      "</ul>\n<table>\n<tr><th class=\"t\">case</th><th>valid runs</th><th>stopping distance [m]</th>"
      "<th>extension [%]</th><th>Kwet</th><th>max slip [%]</th><th>longest release [s]</th>"
      "<th>longest lock [s]</th><th>safety trips</th><th>lowest reservoir [bar]</th><th>result</th></tr>\n";
  for (const WspTestCaseResult& c : r.cases) {
    html += "<tr><td class=\"t\"><a href=\"#" + html_text(c.test_case.name) + "\">" + html_text(c.test_case.name) +
            "</a></td>" + cell(std::to_string(c.valid_runs) + "/" + std::to_string(c.runs.size())) +
            cell(num(c.stopping_distance, "%.1f")) + cell(num(100.0 * c.extension, "%.1f")) +
            cell(num(c.kwet, "%.3f")) +
            cell(num(100.0 * largest(c, [](const WspTestRun& x) { return x.max_slip; }), "%.1f")) +
            cell(num(largest(c, [](const WspTestRun& x) { return x.longest_release; }), "%.2f")) +
            cell(num(largest(c, [](const WspTestRun& x) { return x.longest_lock; }), "%.2f")) +
            cell(num(largest(c, [](const WspTestRun& x) { return static_cast<double>(x.safety_trips); }))) +
            cell(num(lowest_reservoir(c) / 1e5, "%.2f")) + cell(c.passed ? "pass" : "FAIL") + "</tr>\n";
  }
  html += "</table>\n";
  // The verdict's figure, then each case on its own.
  std::size_t k = 0;
  if (k < figures.size() && figures[k].name == "stopping_distance") html += figure_html(figures[k++]);
  for (const WspTestCaseResult& c : r.cases) {
    const std::string& name = c.test_case.name;
    if (k >= figures.size() || !figures[k].name.starts_with(name + "-")) continue;
    html += "<h2 id=\"" + html_text(name) + "\" style=\"page-break-before:always\">" + html_text(name) + ": " +
            (c.passed ? "pass" : "FAIL") + "</h2>\n<p>" + num(c.test_case.speed * 3.6, "%.0f") + " km/h, " +
            html_text(c.test_case.demand) + ", " + rail_names[static_cast<int>(c.test_case.adhesion)] +
            " rail. Mean stopping distance " + num(c.stopping_distance, "%.1f") + " m over " +
            std::to_string(c.valid_runs) + " valid runs" +
            (c.test_case.adhesion == WspTestAdhesion::dry
                 ? std::string(".")
                 : ", " + num(100.0 * c.extension, "%.1f") + " % over dry, Kwet " + num(c.kwet, "%.3f") + ".") +
            " The plots show its first run.</p>\n";
    while (k < figures.size() && figures[k].name.starts_with(name + "-")) html += figure_html(figures[k++]);
  }
  return html + "</body></html>\n";
}

}  // namespace labrador::studies
