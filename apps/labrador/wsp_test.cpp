// `labrador wsp-test`: the EN 15595 WSP test programme (studies/wsp_test.hpp,
// docs/wsp.md §4) on a scenario's train, into wsp-test.csv, report.html and
// its figures (studies/wsp_test_report.hpp).
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "common.hpp"

#include "io/output_directory.hpp"
#include "studies/batch.hpp"
#include "studies/wsp_test_programme.hpp"
#include "studies/wsp_test_report.hpp"

#ifdef LABRADOR_WITH_MPI
#include "mpi/study_mpi.hpp"
#include "mpi/wsp_test_mpi.hpp"
#endif

namespace labrador::cli {
namespace {

struct WspTestOptions {
  std::string scenario = "class158-low-adhesion-wsp";
  std::string criteria = "en15595";
  std::string output = "results/wsp-test";
  unsigned threads = 0;
  bool force = false;
  bool quiet = false;
};

// Every run of the plan on the cores, or on the MPI ranks under mpirun (docs/wsp.md §4).
std::vector<studies::WspTestOutcome> run_all(const WspTestOptions& o, const studies::WspTestPlan& plan,
                                             const studies::WspTestLoader& loader) {
#ifdef LABRADOR_WITH_MPI
  if (mpi::size() > 1) return mpi::run_wsp_test(plan, loader);
#endif
  return studies::run_wsp_test(plan, loader, o.threads > 0 ? o.threads : studies::default_threads());
}

int wsp_test_command(const WspTestOptions& o) {
  const studies::WspTestSpec spec = studies::read_wsp_test_spec(o.criteria);
  const studies::WspTestPlan plan = studies::plan_wsp_test(spec, load(o.scenario));
  const auto loader = [&o](const std::vector<io::Assignment>& edits) { return load(o.scenario, edits); };
#ifdef LABRADOR_WITH_MPI
  // Ranks other than 0 run what rank 0 hands out and write nothing.
  if (mpi::rank() != 0) {
    mpi::serve_wsp_test(plan, loader);
    return ok;
  }
#endif
  io::check_output_directory(o.output, o.force);
  const studies::WspTestResults r = studies::wsp_test_results(plan, run_all(o, plan, loader));

  const std::vector<studies::ReportFigure> figures = studies::wsp_test_figures(r);
  std::vector<io::OutputFile> files = {
      {"wsp-test.csv", [&](std::ostream& out) { out << studies::wsp_test_csv(r); }},
      {"report.html", [&](std::ostream& out) { out << studies::wsp_test_report_html(o.scenario, r, figures); }}};
  for (const studies::ReportFigure& f : figures) {
    files.push_back({"figure-" + f.name + ".svg", [&f](std::ostream& out) { out << f.svg; }});
  }
  io::write_directory(o.output, o.force, files);
  if (!o.quiet || !r.passed) {
    for (const studies::WspTestCaseResult& c : r.cases) {
      for (const std::string& f : c.failures) std::cout << c.test_case.name << ": " << f << "\n";
    }
  }
  if (!o.quiet) {
    std::cout << "wsp-test: " << r.runs << " runs, " << r.cases.size() << " cases: " << (r.passed ? "PASS" : "FAIL")
              << " (" << o.output << "/report.html)\n";
  }
  return r.passed ? ok : validation_failed;
}

}  // namespace

Command add_wsp_test_command(CLI::App& app) {
  auto o = std::make_shared<WspTestOptions>();
  CLI::App* c = app.add_subcommand("wsp-test",
                                   "Run the EN 15595 WSP test programme (docs/wsp.md §4) on a scenario's train and "
                                   "write wsp-test.csv, report.html and its figures");
  c->add_option("scenario", o->scenario,
                "Scenario file, or built-in scenario name, giving the train and its WSP; its initial speed is "
                "taken as the train's maximum (default class158-low-adhesion-wsp)");
  c->add_option("-o,--output", o->output, "Output directory (default results/wsp-test)")
      ->check(output_directory_name());
  c->add_option("--criteria", o->criteria,
                "Programme and pass/fail criteria: a file, or a built-in one by name (default en15595, "
                "scenarios/wsp-tests/en15595.toml)");
  c->add_option("-j,--threads", o->threads, "Runs in parallel (default: all cores; under mpirun, one per rank)")
      ->check(CLI::Range(1u, 1024u));
  c->add_flag("--force", o->force, "Replace an existing non-empty output directory");
  c->add_flag("-q,--quiet", o->quiet, "Print nothing but the verdict's failures");
  return {c, [o] { return wsp_test_command(*o); }};
}

}  // namespace labrador::cli
