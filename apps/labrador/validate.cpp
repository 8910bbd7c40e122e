// `labrador validate`: every validation case, and a report of them.
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "io/results.hpp"
#include "studies/batch.hpp"
#include "studies/validation.hpp"

namespace labrador::cli {
namespace {

struct ValidateArgs {
  std::string output = "validation";
  bool force = false;
  bool quiet = false;
  unsigned threads = studies::default_threads();
};

int validate_command(const ValidateArgs& a) {
  io::check_output_directory(a.output, a.force);
  const studies::ValidationReport report = studies::run_validation(a.threads);
  studies::write_validation(report, a.output, a.force);
  if (!a.quiet || !report.passed()) std::cout << report.summary() << "report: " << a.output << "/report.md\n";
  return report.passed() ? ok : validation_failed;
}

}  // namespace

Command add_validate_command(CLI::App& app) {
  auto a = std::make_shared<ValidateArgs>();
  CLI::App* validate = app.add_subcommand("validate",
                                          "Re-compute every validation case and write a report "
                                          "(report.md and the data as CSV)");
  validate->add_option("-o,--output", a->output, "Report directory (default: validation)")
      ->check(output_directory_name());
  validate->add_flag("--force", a->force, "Replace an existing non-empty report directory");
  validate->add_flag("-q,--quiet", a->quiet, "Print only failures");
  validate->add_option("-j,--threads", a->threads, "Runs in parallel (default: all cores)")
      ->check(CLI::Range(1u, 1024u));
  return {validate, [a] { return validate_command(*a); }};
}

}  // namespace labrador::cli
