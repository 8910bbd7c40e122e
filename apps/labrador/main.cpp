// labrador — command line. No physics here: it loads, runs and writes
// through the library, and maps failures to documented exit codes.
//
// Exit codes: 0 success; 1 internal error; 2 bad input (scenario file,
// command line, output directory); 3 the run failed (non-finite state).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "io/input_error.hpp"
#include "io/param_reference.hpp"
#include "io/results.hpp"
#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"

namespace {

namespace fs = std::filesystem;
using namespace labrador;

enum ExitCode { ok = 0, internal_error = 1, bad_input = 2, run_failed = 3 };

io::LoadedScenario load(const std::string& path) {
  return path.empty() ? io::load_default_scenario() : io::load_scenario_file(path);
}

int run_command(const std::string& scenario, std::string output, bool force, bool quiet) {
  const io::LoadedScenario loaded = load(scenario);
  if (output.empty()) output = "results/" + (scenario.empty() ? std::string("default") : fs::path(scenario).stem().string());
  io::check_output_directory(output, force);

  const auto start = std::chrono::steady_clock::now();
  const RunResult result = labrador::run(loaded.model);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  io::write_results(output, force, loaded, result);
  if (!quiet) {
    std::cout << io::summary_text(loaded, result);
    std::cout << fmt::format("  wall time {:.3f} s; results in {}\n", wall, output);
  }
  if (result.reason == EndReason::non_finite) {
    std::cerr << "labrador: " << result.failure << "\n";
    return run_failed;
  }
  return ok;
}

int check_command(const std::string& scenario) {
  const io::LoadedScenario loaded = load(scenario);
  std::cout << fmt::format("{}: OK — {} vehicle(s), {} wheelsets\n", loaded.source, loaded.model.vehicles.size(),
                           loaded.model.wheelsets.size());
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"labrador — passenger-train braking under low wheel–rail adhesion (LABRADOR model)"};
  app.require_subcommand(1);
  app.footer("Exit codes: 0 success, 1 internal error, 2 bad input (scenario, command line, output directory), "
             "3 run failed (non-finite state).");

  std::string scenario;
  std::string output;
  bool force = false;
  bool quiet = false;
  CLI::App* run = app.add_subcommand("run", "Run a scenario (the built-in default when none is given) and write "
                                            "timeseries.csv, summary.json and scenario.resolved.toml");
  run->add_option("scenario", scenario, "Scenario file (TOML)")->check(CLI::ExistingFile);
  run->add_option("-o,--output", output, "Output directory (default: results/<scenario name>)");
  run->add_flag("--force", force, "Replace an existing non-empty output directory");
  run->add_flag("-q,--quiet", quiet, "Print nothing on success");

  std::string check_file;
  CLI::App* check = app.add_subcommand("check", "Validate a scenario file without running it");
  check->add_option("scenario", check_file, "Scenario file (TOML)")->required()->check(CLI::ExistingFile);

  bool json = false;
  CLI::App* params = app.add_subcommand("params", "List every parameter with unit, default, meaning and source");
  params->add_flag("--json", json, "As JSON");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? ok : bad_input;
  }

  try {
    if (*run) return run_command(scenario, output, force, quiet);
    if (*check) return check_command(check_file);
    if (*params) {
      std::cout << (json ? io::parameter_reference_json() : io::parameter_reference_text());
      return ok;
    }
  } catch (const io::InputError& e) {
    std::cerr << e.what() << "\n";
    return bad_input;
  } catch (const io::OutputError& e) {
    std::cerr << "labrador: " << e.what() << "\n";
    return bad_input;
  } catch (const std::exception& e) {
    std::cerr << "labrador: internal error: " << e.what() << "\n";
    return internal_error;
  }
  return internal_error;
}
