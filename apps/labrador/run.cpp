// `labrador run`: one scenario, or several on all cores, each written to
// its own output directory.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "io/input_error.hpp"
#include "io/progress_line.hpp"
#include "io/results.hpp"
#include "simulation/run.hpp"
#include "simulation/summary.hpp"
#include "studies/batch.hpp"
#include "studies/model_spread.hpp"
#include "stop_signals.hpp"

namespace labrador::cli {
namespace {

namespace fs = std::filesystem;

// Observes a single run: on a terminal and not with -q, shows a progress
// line once the run has taken longer than `delay`, so that quick runs print
// nothing extra.
class RunMonitor {
 public:
  explicit RunMonitor(bool show) : show_(show && ::isatty(STDERR_FILENO) == 1) {}

  RunOptions options(std::stop_token stop) {
    RunOptions o;
    o.stop = std::move(stop);
    o.observer = [this](const RunProgress& p) { observe(p); };
    return o;
  }

  // Clears the progress line, if one was shown.
  ~RunMonitor() {
    if (shown_) std::cerr << "\r\033[K" << std::flush;
  }
  RunMonitor(const RunMonitor&) = delete;
  RunMonitor& operator=(const RunMonitor&) = delete;

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::seconds delay{2};
  static constexpr std::chrono::milliseconds refresh{200};

  void observe(const RunProgress& p) {
    if (!show_) return;
    const Clock::time_point now = Clock::now();
    if (now - start_ < delay || (shown_ && now - last_ < refresh)) return;
    last_ = now;
    shown_ = true;
    std::cerr << '\r' << io::progress_line(p, std::chrono::duration<double>(now - start_).count()) << "\033[K"
              << std::flush;
  }

  bool show_;
  bool shown_ = false;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_;
};

// --format, when given, replaces simulation.format (and so is what the resolved echo says).
using FormatFlag = std::optional<OutputFormat>;

struct RunArgs {
  std::vector<std::string> scenarios;
  std::string output;
  bool force = false;
  bool quiet = false;
  unsigned threads = studies::default_threads();
  bool model_spread = false;  // studies/model_spread.hpp, for a single scenario
  std::string format_name;
  std::vector<std::string> set_args;
};

// The run's summary with the warnings found when its scenario was read.
RunSummary summary_of(const io::LoadedScenario& loaded, const RunResult& result) {
  RunSummary summary = summarise(loaded.model, result);
  const std::vector<WarningSummary> read = io::warning_summaries(loaded);
  summary.warnings.insert(summary.warnings.begin(), read.begin(), read.end());
  return summary;
}

// --set KEY=VALUE, in the order given (a later one wins).
std::vector<io::Assignment> assignments(const std::vector<std::string>& args) {
  std::vector<io::Assignment> edits;
  for (const std::string& arg : args) edits.push_back(io::parse_assignment(arg, "--set " + arg));
  return edits;
}

// The scenario files named: files as given, directories expanded to their
// *.toml files (sorted, so the order never depends on the file system).
std::vector<std::string> scenario_files(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  for (const std::string& arg : args) {
    if (!fs::is_directory(arg)) {
      files.push_back(arg);
      continue;
    }
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(arg)) {
      if (entry.is_regular_file() && entry.path().extension() == ".toml") found.push_back(entry.path().string());
    }
    std::sort(found.begin(), found.end());
    if (found.empty()) throw io::OutputError("directory " + arg + " holds no scenario (*.toml) files");
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

FormatFlag format_flag(const std::string& name) {
  for (const Choice<OutputFormat>& c : output_format_choices) {
    if (c.name == name) return c.value;
  }
  return std::nullopt;  // not given (CLI11 has checked the name)
}

int run_one(const std::string& scenario, std::string output, bool force, bool quiet, bool show_model_spread,
            FormatFlag format, const std::vector<io::Assignment>& edits) {
  io::LoadedScenario loaded = load(scenario, edits);
  // Say which scenario runs when a name chose one from the library.
  if (!quiet && loaded.source.ends_with(builtin)) std::cout << "running " << loaded.source << "\n";
  if (!quiet) print_warnings(loaded);
  if (format) loaded.scenario.simulation.format = *format;
  if (output.empty())
    output = "results/" + (scenario.empty() ? std::string("default") : fs::path(scenario).stem().string());
  io::check_output_directory(output, force);

  const auto start = std::chrono::steady_clock::now();
  RunResult result;
  {
    const StopSignals signals;
    RunMonitor monitor(!quiet);
    result = labrador::run(loaded.model, monitor.options(signals.token()));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result.reason == EndReason::cancelled) {
    std::cerr << fmt::format("labrador: interrupted at t = {:.2f} s; nothing written\n", result.final_state.time);
    return interrupted_exit_code();
  }

  // A failed run writes nothing and keeps what the directory held.
  const bool failed = result.reason == EndReason::non_finite;
  const RunSummary summary = summary_of(loaded, result);
  if (!failed) io::write_results(output, force, loaded, result, summary);
  if (!quiet) {
    std::cout << io::summary_text(loaded, summary);
    if (show_model_spread && !failed) {
      std::cout << studies::model_spread_text(
          studies::model_spread(loaded.model, summary.stopping_distance, studies::default_threads()));
    }
    std::cout << fmt::format("  wall time {:.3f} s; {} {}\n", wall, failed ? "nothing written to" : "results in",
                             output);
  }
  if (failed) {
    std::cerr << "labrador: " << result.failure << "\n";
    return run_failed;
  }
  return ok;
}

// Several scenarios on all cores: one output directory each under `parent`.
int run_many(const std::vector<std::string>& files, std::string parent, bool force, bool quiet, unsigned threads,
             FormatFlag format, const std::vector<io::Assignment>& edits) {
  if (parent.empty()) parent = "results";
  std::vector<io::LoadedScenario> loaded;
  std::vector<std::string> outputs;
  std::vector<io::InputProblem> problems;
  for (const std::string& file : files) {
    try {
      loaded.push_back(load(file, edits));
      if (format) loaded.back().scenario.simulation.format = *format;
      if (!quiet) print_warnings(loaded.back());
    } catch (const io::InputError& e) {
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
      continue;
    }
    const std::string out = (fs::path(parent) / fs::path(file).stem()).string();
    if (std::find(outputs.begin(), outputs.end(), out) != outputs.end()) {
      throw io::OutputError("two scenarios would write to " + out + "; give them different file names");
    }
    outputs.push_back(out);
  }
  if (!problems.empty()) throw io::InputError(problems);
  for (const std::string& out : outputs) io::check_output_directory(out, force);

  std::vector<RunResult> results(loaded.size());
  const auto start = std::chrono::steady_clock::now();
  studies::parallel_for(
      loaded.size(), threads,
      [&](std::size_t i) {
        results[i] = labrador::run(loaded[i].model);
        if (results[i].reason != EndReason::non_finite) {
          io::write_results(outputs[i], force, loaded[i], results[i], summary_of(loaded[i], results[i]));
        }
      },
      [&](std::size_t finished) {
        if (!quiet) std::cerr << fmt::format("\r[{}/{}] runs finished", finished, loaded.size()) << std::flush;
      });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!quiet) std::cerr << "\n";

  int code = ok;
  for (std::size_t i = 0; i < loaded.size(); ++i) {
    const RunResult& r = results[i];
    const double distance = stopping_distance(loaded[i].model, r);
    if (!quiet) {
      std::cout << fmt::format("{:<40} {:>12} {:10.2f} m {:8.2f} s  → {}\n", fs::path(files[i]).filename().string(),
                               end_reason_name(r.reason), distance, r.final_state.time, outputs[i]);
    }
    if (r.reason == EndReason::non_finite) {
      std::cerr << "labrador: " << files[i] << ": " << r.failure << "\n";
      code = run_failed;
    }
  }
  if (!quiet) std::cout << fmt::format("{} runs on {} threads in {:.3f} s\n", loaded.size(), threads, wall);
  return code;
}

int run_command(const RunArgs& a) {
  const std::vector<io::Assignment> edits = assignments(a.set_args);
  const FormatFlag format = format_flag(a.format_name);
  if (a.scenarios.empty()) return run_one("", a.output, a.force, a.quiet, a.model_spread, format, edits);
  const std::vector<std::string> files = scenario_files(a.scenarios);
  if (files.size() == 1 && !fs::is_directory(a.scenarios.front())) {
    return run_one(files.front(), a.output, a.force, a.quiet, a.model_spread, format, edits);
  }
  return run_many(files, a.output, a.force, a.quiet, a.threads, format, edits);
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* run =
      app.add_subcommand("run",
                         "Run scenarios (the built-in default when none is given) and write "
                         "timeseries.csv (or .h5), events.csv, summary.json and scenario.resolved.toml for each");
  run->add_option("scenarios", a->scenarios,
                  "Scenario files (TOML or JSON), directories of them, or names of built-in scenarios (labrador list)");
  run->add_option("-o,--output", a->output,
                  "Output directory of one scenario (default results/<name>); with several, the parent of one "
                  "directory per scenario (default results)")
      ->check(output_directory_name());
  run->add_option("-j,--threads", a->threads, "Runs in parallel when several scenarios are given (default: all cores)")
      ->check(CLI::Range(1u, 1024u));
  run->add_flag("--force", a->force, "Replace an existing non-empty output directory");
  run->add_flag("-q,--quiet", a->quiet, "Print nothing on success (warnings too: summary.json keeps them)");
  run->add_flag("--model-spread", a->model_spread,
                "Rerun a single scenario under the alternative model choices and print the spread of the stopping "
                "distance (docs/model.md §Model choices)");
  std::vector<std::string> format_names;
  for (const Choice<OutputFormat>& c : output_format_choices) format_names.emplace_back(c.name);
  run->add_option("--format", a->format_name,
                  "Time-series file: csv (timeseries.csv) or hdf5 (timeseries.h5); replaces "
                  "simulation.format")
      ->check(CLI::IsMember(format_names));
  run->add_option("--set", a->set_args,
                  "KEY=VALUE: change one key of the scenario, as if written in the file "
                  "(e.g. --set 'environment.initial_speed=\"60 mph\"'); may be repeated")
      ->allow_extra_args(false);
  return {run, [a] { return run_command(*a); }};
}

}  // namespace labrador::cli
