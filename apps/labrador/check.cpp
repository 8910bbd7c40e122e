// `labrador check`: read and compile a scenario file, or read a study file
// and make every run's scenario, without running anything.
#include <cstddef>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "io/toml_document.hpp"
#include "studies/compare.hpp"
#include "studies/study_limits.hpp"
#include "studies/study_run.hpp"

namespace labrador::cli {
namespace {

namespace fs = std::filesystem;

// A study file names its base scenario and its kind at the top; a scenario has
// neither. A file that is not TOML is left to the scenario loader's message.
bool is_study_file(const std::string& file) {
  if (fs::path(file).extension() != ".toml") return false;
  try {
    const io::Node root = io::parse_toml_document(io::read_scenario_file_text(file), file);
    return root.is_table() && (root.find("base") != nullptr || root.find("kind") != nullptr);
  } catch (const io::InputError&) {
    return false;
  }
}

// What `labrador study` refuses before its first run, and then every run's
// scenario made as the study would make it: the problems of every run that
// has any, together (up to `most` of them).
int check_study(const std::string& file) {
  const studies::StudySpec spec = studies::read_study_file(file);
  const studies::BaseScenario base = studies::find_base_scenario(spec.base, fs::path(file).parent_path());
  studies::check_study_limits(spec, base);
  if (spec.kind == studies::StudyKind::compare) studies::check_compare_study(spec, base);
  const studies::StudyResults runs = studies::unfinished_results(spec, false);
  constexpr std::size_t most = 50;
  std::vector<io::InputProblem> problems;
  for (std::size_t i = 0; i < runs.size() && problems.size() < most; ++i) {
    try {
      (void)studies::load_run(spec, base, runs.inputs_of(i), i);
    } catch (const io::InputError& e) {
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
    }
  }
  if (!problems.empty()) throw io::InputError(std::move(problems));
  // Optimisation and calibration make their runs as they search: only the file and its base are checked.
  if (runs.size() == 0)
    std::cout << fmt::format("{}: OK — a study over {}; its runs are made as it searches\n", file, base.source);
  else
    std::cout << fmt::format("{}: OK — {} runs over {}, every one's scenario made\n", file, runs.size(), base.source);
  return ok;
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* check = app.add_subcommand(
      "check", "Validate a scenario file, or a study file and every run it would make, without running it");
  check->add_option("file", *file, "Scenario file (TOML or JSON) or study file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  return {check, [file]() -> int {
            if (is_study_file(*file)) return check_study(*file);
            const io::LoadedScenario loaded = load(*file);
            print_warnings(loaded);
            std::cout << fmt::format("{}: OK — {} vehicle(s), {} wheelsets\n", loaded.source,
                                     loaded.model.vehicles.size(), loaded.model.wheelsets.size());
            return ok;
          }};
}

}  // namespace labrador::cli
