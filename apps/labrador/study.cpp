// `labrador study`: a study file's runs on all cores (or MPI ranks), then
// runs.csv, statistics.csv, … in one new directory. Optimisation and
// calibration run in labrador-study, which has the search libraries.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "io/embedded_files.hpp"
#include "io/progress_line.hpp"
#include "io/results.hpp"
#include "io/scenario_library.hpp"
#include "studies/batch.hpp"
#include "studies/compare.hpp"
#include "studies/study_limits.hpp"
#include "studies/study_run.hpp"
#include "stop_signals.hpp"
#ifdef LABRADOR_WITH_SEARCH
#include "studies/calibration.hpp"
#include "studies/optimisation.hpp"
#endif
#ifdef LABRADOR_WITH_MPI
#include "mpi/study_mpi.hpp"
#endif

namespace labrador::cli {
namespace {

namespace fs = std::filesystem;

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
    return interrupted_exit_code();
  }
  if (!o.quiet) std::cout << summary() << "\nresults in " << o.output << "\n";
  return ok;
}
#endif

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
        const StopSignals signals;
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
      const StopSignals signals;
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
    const StopSignals signals;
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
    const StopSignals signals;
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
    return interrupted_exit_code();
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

}  // namespace

Command add_study_command(CLI::App& app, char** argv) {
  auto o = std::make_shared<StudyOptions>();
  o->threads = studies::default_threads();
  o->argv = argv;
  CLI::App* study =
      app.add_subcommand("study",
                         "Run a study (grid, Monte Carlo, sensitivity, optimisation, calibration or compare over a "
                         "base scenario, docs/studies.md) and write runs.csv, statistics.csv and overrun.csv (a "
                         "compare: comparison.csv and verdict.txt)");
  study->add_option("study", o->file, "Study file (TOML), or a built-in study by name (labrador list)")->required();
  study->add_option("-o,--output", o->output, "Output directory (default results/<study name>)")
      ->check(output_directory_name());
  study->add_option("-j,--threads", o->threads, "Runs in parallel (default: all cores)")->check(CLI::Range(1u, 1024u));
  study->add_flag("--force", o->force, "Replace an existing non-empty output directory");
  study->add_flag("-q,--quiet", o->quiet, "Print nothing on success");
  study->add_flag("--resume", o->resume,
                  "Continue an interrupted study from the runs finished in its output directory");
  return {study, [o] { return study_command(*o); }};
}

}  // namespace labrador::cli
