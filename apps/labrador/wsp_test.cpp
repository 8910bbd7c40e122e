// `labrador wsp-test`: the EN 15595 WSP test programme (studies/wsp_test.hpp,
// docs/wsp.md §4) on a scenario's train, into wsp-test.csv and report.html.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <memory>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "common.hpp"

#include "io/document_reader.hpp"
#include "io/file_text.hpp"
#include "io/output_directory.hpp"
#include "io/scenario_loader.hpp"
#include "io/toml_document.hpp"
#include "simulation/summary.hpp"
#include "studies/batch.hpp"
#include "studies/report_svg.hpp"
#include "studies/study_report.hpp"
#include "studies/wsp_test.hpp"

namespace labrador::cli {
namespace {

using studies::WspTestCaseResult;

std::string num(double x, const char* format = "%.6g") {
  if (std::isnan(x)) return "";
  char text[48];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

studies::WspTestSpec read_spec(const std::string& path) {
  const std::string text = io::read_scenario_file_text(path);
  const io::Node root = io::parse_toml_document(text, path);
  studies::WspTestSpec spec;
  std::vector<io::InputProblem> problems;
  io::read_table(root, "", spec, problems);
  if (!problems.empty()) throw io::InputError(std::move(problems));
  return spec;
}

double mean(const std::vector<double>& x) {
  double s = 0.0;
  for (const double v : x) s += v;
  return x.empty() ? std::nan("") : s / static_cast<double>(x.size());
}

// Over the valid runs of a case: the mean of `f`, or its extreme with `largest`/`smallest`.
template <class F>
double over_runs(const WspTestCaseResult& r, F f) {
  std::vector<double> x;
  for (const auto& run : r.runs) {
    if (run.valid) x.push_back(f(run));
  }
  return mean(x);
}
template <class F>
double largest(const WspTestCaseResult& r, F f) {
  double m = std::nan("");
  for (const auto& run : r.runs) {
    const double v = f(run);
    if (!std::isnan(v)) m = std::isnan(m) ? v : std::max(m, v);
  }
  return m;
}

std::string csv(const std::vector<WspTestCaseResult>& results, std::size_t wheelsets) {
  std::ostringstream out;
  out << "case,speed_kmh,demand,adhesion,runs,valid_runs,stopping_distance_m,extension_pct,kwet,"
         "adhesion_utilisation,max_slip,longest_release_s,longest_lock_s,safety_trips,air_used_m3,"
         "lowest_reservoir_bar";
  for (const char* m : {"slide_time_s", "slide_distance_m", "slide_energy_kJ", "austenitising_time_s"}) {
    for (std::size_t j = 0; j < wheelsets; ++j) out << ",ws" << j + 1 << "_" << m;
  }
  out << ",passed\n";
  static constexpr const char* rails[] = {"dry", "constant", "sudden_change", "patches"};
  for (const WspTestCaseResult& r : results) {
    const auto& c = r.test_case;
    out << c.name << "," << num(c.speed * 3.6) << "," << c.demand << "," << rails[static_cast<int>(c.adhesion)] << ","
        << r.runs.size() << "," << r.valid_runs << "," << num(r.stopping_distance, "%.3f") << ","
        << num(100.0 * r.extension, "%.3f") << "," << num(r.kwet, "%.4f") << ","
        << num(over_runs(r, [](const auto& x) { return x.adhesion_utilisation; }), "%.4f") << ","
        << num(largest(r, [](const auto& x) { return x.max_slip; }), "%.4f") << ","
        << num(largest(r, [](const auto& x) { return x.longest_release; }), "%.2f") << ","
        << num(largest(r, [](const auto& x) { return x.longest_lock; }), "%.2f") << ","
        << num(largest(r, [](const auto& x) { return static_cast<double>(x.safety_trips); })) << ","
        << num(over_runs(r, [](const auto& x) { return x.air_used; }), "%.4f") << ","
        << num(-largest(r, [](const auto& x) { return -x.lowest_reservoir_pressure; }) / 1e5, "%.3f");
    const auto per_wheelset = [&](auto field, double scale) {
      for (std::size_t j = 0; j < wheelsets; ++j) {
        out << ","
            << num(over_runs(r, [&](const auto& x) { return j < (x.*field).size() ? (x.*field)[j] : 0.0; }) * scale,
                   "%.4g");
      }
    };
    per_wheelset(&studies::WspTestRun::slide_time, 1.0);
    per_wheelset(&studies::WspTestRun::slide_distance, 1.0);
    per_wheelset(&studies::WspTestRun::slide_energy, 1e-3);
    per_wheelset(&studies::WspTestRun::austenitising_time, 1.0);
    out << "," << (r.passed ? "yes" : "no") << "\n";
  }
  return out.str();
}

struct WspTestOptions {
  std::string scenario = "class158-low-adhesion-wsp";
  std::string criteria = "scenarios/wsp-tests/en15595.toml";
  std::string output = "results/wsp-test";
  unsigned threads = 0;
  bool force = false;
  bool quiet = false;
};

std::string report(const std::string& scenario, const std::vector<WspTestCaseResult>& results, bool passed) {
  using studies::html_text;
  std::string html = studies::report_head("WSP test programme (EN 15595) — " + scenario);
  html += std::string("<h2>Verdict: ") + (passed ? "PASS" : "FAIL") + "</h2>\n<ul>\n";
  for (const WspTestCaseResult& r : results) {
    for (const std::string& f : r.failures) html += "<li>" + html_text(r.test_case.name + ": " + f) + "</li>\n";
  }
  html +=
      "</ul>\n<table>\n<tr><th>case</th><th>valid runs</th><th>stopping distance [m]</th>"
      "<th>extension [%]</th><th>Kwet</th><th>result</th></tr>\n";
  std::vector<studies::Interval> rows;
  for (const WspTestCaseResult& r : results) {
    html += "<tr><td>" + html_text(r.test_case.name) + "</td><td>" + std::to_string(r.valid_runs) + "/" +
            std::to_string(r.runs.size()) + "</td><td>" + num(r.stopping_distance, "%.1f") + "</td><td>" +
            num(100.0 * r.extension, "%.1f") + "</td><td>" + num(r.kwet, "%.3f") + "</td><td>" +
            (r.passed ? "pass" : "fail") + "</td></tr>\n";
    double low = r.stopping_distance;
    double high = r.stopping_distance;
    for (const auto& run : r.runs) {
      if (!run.valid) continue;
      low = std::min(low, run.stopping_distance);
      high = std::max(high, run.stopping_distance);
    }
    if (!std::isnan(r.stopping_distance)) rows.push_back({r.test_case.name, r.stopping_distance, low, high});
  }
  html += "</table>\n";
  html += studies::figure_html(
      {"stopping_distance", "Mean stopping distance of each case, range of its valid runs",
       studies::svg_intervals(rows, 0.0, {"Stopping distance per case", "stopping distance [m]", ""}, true)});
  return html + "</body></html>\n";
}

int wsp_test_command(const WspTestOptions& o) {
  const studies::WspTestSpec spec = read_spec(o.criteria);
  io::check_output_directory(o.output, o.force);
  const io::LoadedScenario base = load(o.scenario);
  const std::size_t wheelsets = base.model.vehicles.front().wheelset_count;
  const std::vector<studies::WspTestCase> cases = studies::wsp_test_cases(spec.programme, base.model.initial_speed);

  // Every run compiled first (bad edits fail before any run), then all run on the cores.
  std::vector<io::LoadedScenario> loaded;
  std::vector<std::size_t> case_of;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const int runs = cases[i].adhesion == studies::WspTestAdhesion::dry ? 1 : spec.programme.runs;
    for (int k = 0; k < runs; ++k) {
      loaded.push_back(load(o.scenario, studies::wsp_test_edits(spec.programme, cases[i], k, wheelsets)));
      case_of.push_back(i);
    }
  }
  std::vector<const Model*> models;
  for (const io::LoadedScenario& l : loaded) models.push_back(&l.model);
  const std::vector<RunResult> results =
      studies::run_all(models, o.threads > 0 ? o.threads : studies::default_threads());
  std::vector<std::vector<studies::WspTestRun>> runs(cases.size());
  for (std::size_t k = 0; k < results.size(); ++k) {
    runs[case_of[k]].push_back(studies::wsp_test_run(summarise(*models[k], results[k])));
  }
  const std::vector<WspTestCaseResult> judged = studies::wsp_test_results(spec.criteria, cases, std::move(runs));
  bool passed = true;
  for (const WspTestCaseResult& r : judged) passed = passed && r.passed;

  const std::string table = csv(judged, base.model.wheelsets.size());
  const std::string html = report(o.scenario, judged, passed);
  io::write_directory(o.output, o.force,
                      {{"wsp-test.csv", [&](std::ostream& out) { out << table; }},
                       {"report.html", [&](std::ostream& out) { out << html; }}});
  if (!o.quiet || !passed) {
    for (const WspTestCaseResult& r : judged) {
      for (const std::string& f : r.failures) std::cout << r.test_case.name << ": " << f << "\n";
    }
  }
  if (!o.quiet) {
    std::cout << "wsp-test: " << results.size() << " runs, " << judged.size()
              << " cases: " << (passed ? "PASS" : "FAIL") << " (" << o.output << "/report.html)\n";
  }
  return passed ? ok : validation_failed;
}

}  // namespace

Command add_wsp_test_command(CLI::App& app) {
  auto o = std::make_shared<WspTestOptions>();
  CLI::App* c = app.add_subcommand("wsp-test",
                                   "Run the EN 15595 WSP test programme (docs/wsp.md §4) on a scenario's train and "
                                   "write wsp-test.csv and report.html");
  c->add_option("scenario", o->scenario,
                "Scenario file, or built-in scenario name, giving the train and its WSP; its initial speed is "
                "taken as the train's maximum (default class158-low-adhesion-wsp)");
  c->add_option("-o,--output", o->output, "Output directory (default results/wsp-test)")
      ->check(output_directory_name());
  c->add_option("--criteria", o->criteria,
                "Programme and pass/fail criteria (default scenarios/wsp-tests/en15595.toml)");
  c->add_option("-j,--threads", o->threads, "Runs in parallel (default: all cores)")->check(CLI::Range(1u, 1024u));
  c->add_flag("--force", o->force, "Replace an existing non-empty output directory");
  c->add_flag("-q,--quiet", o->quiet, "Print nothing but the verdict's failures");
  return {c, [o] { return wsp_test_command(*o); }};
}

}  // namespace labrador::cli
