// labrador — command line. No physics here: it loads, runs and writes
// through the library, and maps failures to documented exit codes.
//
// Exit codes: 0 success; 1 internal error; 2 bad input (scenario file,
// command line, output directory); 3 the run failed (non-finite state);
// 4 a validation case failed; 128 + the signal's number when stopped by
// Ctrl-C (130), SIGTERM (143) or SIGHUP (129): a run writes nothing, a study
// keeps the runs finished so far (--resume continues it; stop_signals.hpp).
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <thread>
#include <utility>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "io/document_edit.hpp"
#include "io/embedded_files.hpp"
#include "io/input_error.hpp"
#include "io/param_reference.hpp"
#include "io/progress_line.hpp"
#include "io/results.hpp"
#include "io/scenario_library.hpp"
#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"
#include "simulation/summary.hpp"
#include "wsp_test_command.hpp"
#include "studies/batch.hpp"
#include "studies/compare.hpp"
#include "studies/model_spread.hpp"
#include "studies/study_limits.hpp"
#include "studies/study_run.hpp"
#include "studies/validation.hpp"
#include "stop_signals.hpp"
#ifdef LABRADOR_WITH_SEARCH
#include "studies/calibration.hpp"
#include "studies/optimisation.hpp"
#endif
#ifdef LABRADOR_WITH_MPI
#include "mpi/study_mpi.hpp"
#endif

namespace {

namespace fs = std::filesystem;
using namespace labrador;

// How a scenario's source ends when it came from the built-in library.
constexpr std::string_view builtin = " (built in)";

// `labrador run --model-spread` (studies/model_spread.hpp), for a single scenario.
bool show_model_spread = false;

enum ExitCode { ok = 0, internal_error = 1, bad_input = 2, run_failed = 3, validation_failed = 4 };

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

// A valid scenario cannot make a run go non-finite, so the tests of that path
// (exit 3, nothing written) set LABRADOR_TEST_NON_FINITE=1: the compiled model
// is corrupted as tests/simulation/non_finite_test.cpp does.
void inject_test_fault(io::LoadedScenario& loaded) {
  const char* fault = std::getenv("LABRADOR_TEST_NON_FINITE");
  if (fault != nullptr && std::string_view(fault) == "1" && !loaded.model.wheelsets.empty()) {
    loaded.model.wheelsets.front().wheel.radius = std::numeric_limits<double>::quiet_NaN();
    loaded.model.wheelset_batches = wheelset_batches(loaded.model);
  }
}

// A name that is not what the command takes: bad input, naming what it may be.
// `near`: the library name closest to a misspelt one, if any.
[[noreturn]] void bad_name(const std::string& name, std::string problem, std::string expected,
                           const std::optional<std::string>& near = std::nullopt) {
  io::InputProblem p;
  p.file = name;
  p.problem = std::move(problem);
  if (near) p.suggestion = *near;
  p.expected = std::move(expected);
  throw io::InputError({p});
}

// A file, or else a scenario of the built-in library by name (`labrador list`).
io::LoadedScenario load_named(const std::string& name, const std::vector<io::Assignment>& edits) {
  if (fs::exists(name)) return io::load_scenario_file(name, edits);
  const io::LibraryEntry* entry = io::find_library_entry(name);
  if (entry != nullptr && entry->kind == io::LibraryKind::study) {
    bad_name(name, "this is a study, not a scenario", "labrador study " + name);
  }
  if (entry != nullptr && entry->kind != io::LibraryKind::preset) {
    return io::load_scenario_text(entry->text, "scenarios/" + std::string(entry->path) + std::string(builtin), edits);
  }
  if (entry != nullptr) {
    bad_name(name, "this is a train preset, not a scenario",
             "a scenario that uses it: [train] preset = \"" + name + "\"");
  }
  bad_name(name, "no such file, nor a built-in scenario of that name",
           "a scenario file or one of (labrador list): " + io::runnable_names(),
           io::closest_library_name(
               name, {io::LibraryKind::scenario, io::LibraryKind::validation, io::LibraryKind::benchmark}));
}

io::LoadedScenario load(const std::string& path, const std::vector<io::Assignment>& edits = {}) {
  io::LoadedScenario loaded = path.empty() ? io::load_default_scenario(edits) : load_named(path, edits);
  inject_test_fault(loaded);
  return loaded;
}

// Unusual values, before the run; -q leaves them to summary.json.
void print_warnings(const io::LoadedScenario& loaded) {
  for (const io::InputProblem& w : loaded.warnings) std::cerr << w.message() << "\n";
}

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

// --format, when given, replaces simulation.format (and so is what the resolved echo says).
using FormatFlag = std::optional<OutputFormat>;

FormatFlag format_flag(const std::string& name) {
  for (const Choice<OutputFormat>& c : output_format_choices) {
    if (c.name == name) return c.value;
  }
  return std::nullopt;  // not given (CLI11 has checked the name)
}

int run_one(const std::string& scenario, std::string output, bool force, bool quiet, FormatFlag format,
            const std::vector<io::Assignment>& edits) {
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
    const cli::StopSignals signals;
    RunMonitor monitor(!quiet);
    result = labrador::run(loaded.model, monitor.options(signals.token()));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result.reason == EndReason::cancelled) {
    std::cerr << fmt::format("labrador: interrupted at t = {:.2f} s; nothing written\n", result.final_state.time);
    return cli::interrupted_exit_code();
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

int run_command(const std::vector<std::string>& args, const std::string& output, bool force, bool quiet,
                unsigned threads, FormatFlag format, const std::vector<std::string>& set_args) {
  const std::vector<io::Assignment> edits = assignments(set_args);
  if (args.empty()) return run_one("", output, force, quiet, format, edits);
  const std::vector<std::string> files = scenario_files(args);
  if (files.size() == 1 && !fs::is_directory(args.front())) {
    return run_one(files.front(), output, force, quiet, format, edits);
  }
  return run_many(files, output, force, quiet, threads, format, edits);
}

// A study: every run on `threads` workers (or MPI ranks), then runs.csv, statistics.csv, … in one new directory.
struct StudyOptions {
  std::string file;
  std::string output;
  bool force = false;
  bool quiet = false;
  bool resume = false;
  unsigned threads = 1;
  char** argv = nullptr;  // the command line, for handing over to labrador-study
};

// The `[k/N] runs` line of a study on a terminal (not with -q), `before` of
// them finished by an earlier, interrupted run (--resume).
class StudyProgress {
 public:
  StudyProgress(bool quiet, std::size_t total, std::size_t before)
      : show_(!quiet && ::isatty(STDERR_FILENO) == 1), total_(total), before_(before) {}
  void operator()(std::size_t finished) const {
    // A search may run past its budget's estimate (a calibration's retried steps).
    if (show_)
      std::cerr << '\r' << io::batch_progress_line(finished, std::max(total_, finished), before_, elapsed()) << "\033[K"
                << std::flush;
  }
  [[nodiscard]] std::function<void(std::size_t)> callback() const {
    return [this](std::size_t finished) { (*this)(finished); };
  }
  void clear() const {
    if (show_) std::cerr << "\r\033[K" << std::flush;
  }
  [[nodiscard]] double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool show_;
  std::size_t total_, before_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

#ifdef LABRADOR_WITH_SEARCH
// The end of an optimisation or calibration: a stopped one says how to go on (exit 128 + signal).
int search_ended(const StudyOptions& o, bool complete, std::size_t evaluations, const std::string& resume,
                 const std::function<std::string()>& summary) {
  if (!complete) {
    std::cerr << fmt::format(
        "labrador: interrupted; {} evaluations finished, kept in {} with the best so far; to go on:\n  {}\n",
        evaluations, o.output, resume);
    return cli::interrupted_exit_code();
  }
  if (!o.quiet) std::cout << summary() << "\nresults in " << o.output << "\n";
  return ok;
}
#endif

// Runs the program `name` beside this one with `argv` in place of this
// process; returns only by throwing, when it cannot.
[[noreturn]] void hand_over(const char* name, char** argv) {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const std::string program = (self.parent_path() / name).string();
  ::execv(program.c_str(), argv);
  throw io::OutputError(
      fmt::format("{} needs the program {} beside {}: {}", argv[0], name, self.string(), std::strerror(errno)));
}

int study_command(StudyOptions o) {
  // A file, or else a study of the built-in library by name (`labrador list`).
  const io::LibraryEntry* entry = fs::exists(o.file) ? nullptr : io::find_library_entry(o.file);
  if (!fs::exists(o.file) && (entry == nullptr || entry->kind != io::LibraryKind::study)) {
    bad_name(o.file, "no such file, nor a built-in study of that name", "a study file, or a study of labrador list",
             io::closest_library_name(o.file, {io::LibraryKind::study}));
  }
  const studies::StudySpec spec = entry ? studies::read_study_text(entry->text, "scenarios/" + std::string(entry->path))
                                        : studies::read_study_file(o.file);
  const studies::BaseScenario base =
      studies::find_base_scenario(spec.base, entry ? "" : fs::path(o.file).parent_path());
  studies::check_study_limits(spec, base);
  if (spec.kind == studies::StudyKind::compare) studies::check_compare_study(spec, base);
  if (o.output.empty()) o.output = "results/" + fs::path(o.file).stem().string();
  const std::string resume = "labrador study " + o.file + " --resume -o " + o.output;
  if (spec.kind == studies::StudyKind::optimisation || spec.kind == studies::StudyKind::calibration) {
#ifndef LABRADOR_WITH_SEARCH
    hand_over("labrador-study", o.argv);
#else
#ifdef LABRADOR_WITH_MPI
    // An optimisation's next runs depend on its last: rank 0 searches on its threads.
    if (mpi::rank() != 0) return ok;
#endif
    if (!o.resume) io::check_output_directory(o.output, o.force);
    // Interrupted, a search keeps its history; --resume runs it again from
    // the start, answering the points evaluated from it (studies/optimisation_resume.hpp).
    const std::size_t budget = studies::evaluation_budget(spec);
    if (spec.kind == studies::StudyKind::optimisation) {
      const studies::SavedRuns saved =
          o.resume ? studies::read_saved_evaluations(o.output, spec, base) : studies::SavedRuns{};
      const StudyProgress progress(o.quiet, budget, saved.size());
      studies::OptimisationResult r;
      {
        const cli::StopSignals signals;
        r = studies::optimise(spec, base, o.threads, {signals.token(), progress.callback()}, saved);
      }
      progress.clear();
      studies::write_optimisation(o.output, o.force || o.resume, spec, base, r, resume);
      return search_ended(o, r.complete, r.x.size(), resume, [&] { return studies::optimisation_summary(spec, r); });
    }
    // Beside the study file; a built-in study's is built in beside it, under scenarios/.
    const fs::path measured_file =
        ((entry ? fs::path(entry->path) : fs::path(o.file)).parent_path() / spec.calibration.measured)
            .lexically_normal();
    const std::optional<std::string_view> builtin_text =
        entry ? io::find_embedded_file(measured_file.generic_string()) : std::nullopt;
    const studies::MeasuredRun measured =
        builtin_text ? studies::parse_measured_run(*builtin_text, "scenarios" / measured_file, spec.calibration)
                     : studies::read_measured_run(measured_file, spec.calibration);
    const studies::SavedTraces saved =
        o.resume ? studies::read_saved_traces(o.output, spec, base, measured) : studies::SavedTraces{};
    const StudyProgress progress(o.quiet, budget, saved.size());
    studies::CalibrationResult r;
    {
      const cli::StopSignals signals;
      r = studies::calibrate(spec, base, measured, o.threads, {signals.token(), progress.callback()}, saved);
    }
    progress.clear();
    studies::write_calibration(o.output, o.force || o.resume, spec, base, r, resume);
    return search_ended(o, r.complete, r.evaluated.size(), resume,
                        [&] { return studies::calibration_summary(spec, r); });
#endif
  }
#ifdef LABRADOR_WITH_MPI
  // Ranks other than 0 run what rank 0 hands out and write nothing.
  if (mpi::rank() != 0) {
    const cli::StopSignals signals;
    mpi::serve_study(spec, base, signals.token());
    return ok;
  }
#endif
  if (!o.resume) io::check_output_directory(o.output, o.force);
  studies::StudyResults results = studies::unfinished_results(spec);
  if (o.resume) studies::read_finished_runs(o.output, spec, base, results);
  const std::size_t before = results.finished_count();

  const std::size_t total = results.finished.size();
  const StudyProgress progress(o.quiet, total, before);
  {
    const cli::StopSignals signals;
#ifdef LABRADOR_WITH_MPI
    if (mpi::size() > 1) {
      mpi::run_study(results, progress.callback(), signals.token());
    } else {
      studies::run_study(spec, base, o.threads, results, signals.token(), progress.callback());
    }
#else
    studies::run_study(spec, base, o.threads, results, signals.token(), progress.callback());
#endif
  }
  progress.clear();
  studies::write_study(o.output, o.force || o.resume, spec, base, results, resume);
  if (!results.complete()) {
    std::cerr << fmt::format("labrador: interrupted; {} of {} runs finished, kept in {}; to run the others:\n  {}\n",
                             results.finished_count(), total, o.output, resume);
    return cli::interrupted_exit_code();
  }
  if (!o.quiet) {
    std::string on = fmt::format("{} threads", o.threads);
#ifdef LABRADOR_WITH_MPI
    if (mpi::size() > 1) on = fmt::format("{} MPI ranks", mpi::size());
#endif
    const std::string resumed = before > 0 ? fmt::format(" ({} of them now)", total - before) : "";
    std::cout << fmt::format("{} runs{} on {} in {:.3f} s; results in {}\n", total, resumed, on, progress.elapsed(),
                             o.output);
    if (spec.kind == studies::StudyKind::compare)
      std::cout << studies::verdict_text(spec, studies::compare_configurations(spec, results));
  }
  return ok;
}

int validate_command(const std::string& output, bool force, bool quiet, unsigned threads) {
  io::check_output_directory(output, force);
  const studies::ValidationReport report = studies::run_validation(threads);
  studies::write_validation(report, output, force);
  if (!quiet || !report.passed()) std::cout << report.summary() << "report: " << output << "/report.md\n";
  return report.passed() ? ok : validation_failed;
}

int list_command() {
  constexpr std::pair<io::LibraryKind, const char*> groups[] = {
      {io::LibraryKind::preset, "Train presets ([train] preset = \"NAME\"; labrador show NAME):"},
      {io::LibraryKind::scenario, "Scenarios (labrador run NAME; labrador show NAME):"},
      {io::LibraryKind::validation, "Validation cases (labrador validate runs them all):"},
      {io::LibraryKind::benchmark, "Benchmark stops (scripts/bench.sh):"},
      {io::LibraryKind::study, "Studies (labrador study NAME; docs/studies.md):"},
  };
  const std::vector<io::LibraryEntry> entries = io::library_entries();
  std::size_t width = 0;
  for (const io::LibraryEntry& e : entries) width = std::max(width, e.name.size());
  for (const auto& [kind, heading] : groups) {
    std::cout << heading << "\n";
    for (const io::LibraryEntry& e : entries) {
      if (e.kind == kind) std::cout << fmt::format("  {:<{}}  {}\n", e.name, width, e.title);
    }
  }
  return ok;
}

int show_command(const std::string& name) {
  const io::LibraryEntry* entry = io::find_library_entry(name);
  if (entry == nullptr) {
    bad_name(
        name, "no built-in scenario or preset of that name",
        "one of (labrador list): " + io::runnable_names() + ", or a preset",
        io::closest_library_name(name, {io::LibraryKind::preset, io::LibraryKind::scenario, io::LibraryKind::validation,
                                        io::LibraryKind::benchmark, io::LibraryKind::study}));
  }
  std::cout << entry->text;
  return ok;
}

int check_command(const std::string& scenario) {
  const io::LoadedScenario loaded = load(scenario);
  print_warnings(loaded);
  std::cout << fmt::format("{}: OK — {} vehicle(s), {} wheelsets\n", loaded.source, loaded.model.vehicles.size(),
                           loaded.model.wheelsets.size());
  return ok;
}

// `labrador serve ARGS`: the server is its own executable, labrador-serve,
// beside this one (apps/serve/): Debian's cpp-httplib is a shared library,
// and loading it (with OpenSSL) would cost every other command its start-up
// time (README "Performance").
[[noreturn]] void serve_command(int argc, char** argv) {
  const int at = static_cast<int>(std::find(argv, argv + argc, std::string_view("serve")) - argv);
  argv[at] = const_cast<char*>("labrador serve");  // its name in messages
  hand_over("labrador-serve", argv + at);
}

// The project version, with `git describe` of the checkout it was configured from.
std::string version_text() {
  std::string text = "labrador " LABRADOR_VERSION;
  if (!std::string_view(LABRADOR_GIT_DESCRIBE).empty()) text += " (git " LABRADOR_GIT_DESCRIBE ")";
  return text;
}

#ifndef LABRADOR_WITH_MPI
// labrador has no MPI (its initialisation and transport plugins would slow
// every command's start-up): started by mpirun or srun, it hands over to labrador-mpi beside it, built
// with LABRADOR_MPI, so `mpirun -n N labrador study …` works and start-up of
// every other use pays one getenv (docs/studies.md, "MPI").
void exec_mpi_build_under_mpi_launcher(char** argv) {
  if (std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr && std::getenv("PMI_SIZE") == nullptr &&
      std::getenv("PMIX_RANK") == nullptr) {
    return;
  }
  std::error_code ec;
  const fs::path mpi_build = fs::read_symlink("/proc/self/exe", ec).parent_path() / "labrador-mpi";
  if (!ec && fs::exists(mpi_build)) ::execv(mpi_build.c_str(), argv);
  std::cerr << "labrador: started by an MPI launcher, but " << mpi_build
            << " (built with -DLABRADOR_MPI=ON) is not there\n";
  std::exit(bad_input);  // each rank alone would write the same results
}
#endif

}  // namespace

int main(int argc, char** argv) {
#ifdef LABRADOR_WITH_MPI
  // mpirun passes SIGTERM to every rank: the others must live on, to
  // MPI_Finalize, until rank 0 has written the runs finished.
  std::optional<cli::StopSignals> worker_signals;
  const mpi::Session session(argc, argv);
  if (mpi::rank() != 0) worker_signals.emplace();
#else
  exec_mpi_build_under_mpi_launcher(argv);
#endif
  studies::keep_freed_memory();
  CLI::App app{"labrador — passenger-train braking under low wheel–rail adhesion (LABRADOR model)"};
  app.set_version_flag("--version", version_text());
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success, 1 internal error, 2 bad input (scenario, command line, output directory), "
      "3 run failed (non-finite state), 4 a validation case failed, 128 + signal when stopped: 130 Ctrl-C, 143 "
      "SIGTERM, 129 SIGHUP (a run writes nothing, a study keeps the runs finished).");

  std::vector<std::string> scenarios;
  std::string output;
  bool force = false;
  bool quiet = false;
  unsigned threads = studies::default_threads();
  CLI::App* run =
      app.add_subcommand("run",
                         "Run scenarios (the built-in default when none is given) and write "
                         "timeseries.csv (or .h5), events.csv, summary.json and scenario.resolved.toml for each");
  run->add_option("scenarios", scenarios,
                  "Scenario files (TOML or JSON), directories of them, or names of built-in scenarios (labrador list)");
  run->add_option("-o,--output", output,
                  "Output directory of one scenario (default results/<name>); with several, the parent of one "
                  "directory per scenario (default results)");
  run->add_option("-j,--threads", threads, "Runs in parallel when several scenarios are given (default: all cores)")
      ->check(CLI::Range(1u, 1024u));
  run->add_flag("--force", force, "Replace an existing non-empty output directory");
  run->add_flag("-q,--quiet", quiet, "Print nothing on success (warnings too: summary.json keeps them)");
  run->add_flag("--model-spread", show_model_spread,
                "Rerun a single scenario under the alternative model choices and print the spread of the stopping "
                "distance (docs/model.md §Model choices)");
  std::vector<std::string> format_names;
  for (const Choice<OutputFormat>& c : output_format_choices) format_names.emplace_back(c.name);
  std::string format_name;
  run->add_option("--format", format_name,
                  "Time-series file: csv (timeseries.csv) or hdf5 (timeseries.h5); replaces "
                  "simulation.format")
      ->check(CLI::IsMember(format_names));

  std::string check_file;
  std::vector<std::string> set_args;
  run->add_option("--set", set_args,
                  "KEY=VALUE: change one key of the scenario, as if written in the file "
                  "(e.g. --set 'environment.initial_speed=\"60 mph\"'); may be repeated")
      ->allow_extra_args(false);

  CLI::App* check = app.add_subcommand("check", "Validate a scenario file without running it");
  check->add_option("scenario", check_file, "Scenario file (TOML)")->required()->check(CLI::ExistingFile);

  std::string validation_output = "validation";
  bool validation_force = false;
  bool validation_quiet = false;
  unsigned validation_threads = studies::default_threads();
  CLI::App* validate = app.add_subcommand("validate",
                                          "Re-compute every validation case and write a report "
                                          "(report.md and the data as CSV)");
  validate->add_option("-o,--output", validation_output, "Report directory (default: validation)");
  validate->add_flag("--force", validation_force, "Replace an existing non-empty report directory");
  validate->add_flag("-q,--quiet", validation_quiet, "Print only failures");
  validate->add_option("-j,--threads", validation_threads, "Runs in parallel (default: all cores)")
      ->check(CLI::Range(1u, 1024u));

  std::string study_file;
  std::string study_output;
  bool study_force = false;
  bool study_quiet = false;
  unsigned study_threads = studies::default_threads();
  CLI::App* study =
      app.add_subcommand("study",
                         "Run a study (grid, Monte Carlo, sensitivity, optimisation, calibration or compare over a "
                         "base scenario, docs/studies.md) and write runs.csv, statistics.csv and overrun.csv (a "
                         "compare: comparison.csv and verdict.txt)");
  study->add_option("study", study_file, "Study file (TOML), or a built-in study by name (labrador list)")->required();
  study->add_option("-o,--output", study_output, "Output directory (default results/<study name>)");
  study->add_option("-j,--threads", study_threads, "Runs in parallel (default: all cores)")
      ->check(CLI::Range(1u, 1024u));
  study->add_flag("--force", study_force, "Replace an existing non-empty output directory");
  study->add_flag("-q,--quiet", study_quiet, "Print nothing on success");
  bool study_resume = false;
  study->add_flag("--resume", study_resume,
                  "Continue an interrupted study from the runs finished in its output directory");

  CLI::App* list = app.add_subcommand("list", "List the built-in train presets and scenarios with their titles");

  std::string show_name;
  CLI::App* show = app.add_subcommand("show", "Print a built-in scenario or preset (TOML), to start a scenario from");
  show->add_option("name", show_name, "Its name, as labrador list gives it")->required();

  bool json = false;
  CLI::App* params = app.add_subcommand("params", "List every parameter with unit, default, meaning and source");
  params->add_flag("--json", json, "As JSON");

  const cli::WspTestCommand wsp_test(app);

  // Its options are labrador-serve's, which parses them (`labrador serve --help`).
  CLI::App* serve = app.add_subcommand("serve",
                                       "Start the browser workbench (docs/workbench.md): the page and its "
                                       "JSON API over HTTP, on this machine only unless --host says otherwise");
  serve->prefix_command();
  serve->set_help_flag();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? ok : bad_input;
  }

  try {
    if (*serve) serve_command(argc, argv);
    if (*run) return run_command(scenarios, output, force, quiet, threads, format_flag(format_name), set_args);
    if (*check) return check_command(check_file);
    if (*study)
      return study_command({study_file, study_output, study_force, study_quiet, study_resume, study_threads, argv});
    if (wsp_test.chosen()) return wsp_test.run();
    if (*list) return list_command();
    if (*show) return show_command(show_name);
    if (*validate) return validate_command(validation_output, validation_force, validation_quiet, validation_threads);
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
