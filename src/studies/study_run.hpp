// studies/study_run.hpp — running a study and writing what it found.
//
// Each run is the base document edited by the study's fixed `set` keys and
// then by its own varied values (io/document_edit.hpp), read and compiled
// like any scenario, run and summarised. Runs go over the thread pool
// (studies/batch.hpp) or MPI ranks (mpi/study_mpi.hpp); each is a function of
// its index alone, so the table is bit-identical with any number of either.
//
// A stop request (Ctrl-C) ends the runs in flight and starts no more; the
// runs finished so far are kept, and `--resume` runs only the others, reading
// the finished ones back from runs.csv (numbers there read back to the same
// double), so a resumed study writes the table an uninterrupted one writes.
//
// A study writes into a new directory, atomically (io/results.hpp):
//   runs.csv            a row per finished run, in run order: run number,
//                       varied keys, end reason, every measure of the
//                       summary (studies/summary_measures.hpp); written to a
//                       temporary file as the runs finish and copied in, so
//                       a study's memory does not grow with its rows
//                       (studies/runs_table.hpp)
//   INCOMPLETE          only when stopped early: how many runs are finished
//                       and the command that resumes the study
// and, once every run is finished:
//   runs.h5             the table as HDF5 (studies/runs_hdf5.hpp)
//   statistics.csv      per measure: count, mean, standard deviation,
//                       percentiles 5, 50, 95, 99
//   overrun.csv         with overrun_limit: P(stopping distance > limit) with
//                       its Wilson 95 % interval after 10, 20, 50, 100, … runs
//                       and all of them (the last row)
//   report.html         the report; figure-*.svg its figures (studies/study_report.hpp)
//   sensitivity.csv     for kind = "sensitivity" (sensitivity_csv below)
//   study.resolved.toml the study with every default written out (also when
//                       incomplete: --resume checks the study is unchanged)
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <stop_token>
#include <string>
#include <vector>

#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"
#include "studies/runs_table.hpp"
#include "studies/study_spec.hpp"

namespace labrador::studies {

// What one run ends with and measures.
struct StudyRow {
  EndReason end = EndReason::standstill;  // cancelled: stopped, not finished
  std::vector<double> values;
};

// What a study keeps of its runs in memory. Every run's row goes to
// runs.csv as it finishes (`table`, studies/runs_table.hpp); kept here are
// its end reason and the measures the study's statistics need: a compare
// study's stopping distance and compared measures (studies/compare.hpp),
// 6 doubles a run; the other kinds' every measure, which statistics.csv
// summarises. The varied values are kept per point of the design: a compare
// study's draw serves each of its configurations and model variants.
struct StudyResults {
  std::vector<std::string> measures;          // runs.csv's measure columns (summary_measures.hpp)
  std::vector<std::size_t> kept;              // the measures kept: indices into `measures`
  std::vector<std::vector<io::Node>> inputs;  // per point of the design, the varied values
  std::size_t runs_per_input = 1;             // a compare study's cells per draw
  std::vector<std::string> cells;             // a compare study's per cell: "configuration,model_variant"
  std::vector<EndReason> ends;                // per run
  std::vector<double> values;                 // per run, its kept measures, in the order of `kept`
  // Per run: 1 once run to its end (or read back for --resume). Bytes, not
  // vector<bool>'s shared bits: workers set their own runs' at once.
  std::vector<unsigned char> finished;
  // runs.csv as the runs finish, shared by copies; null for a search's
  // runs, whose every measure is kept (runs_csv writes them from memory).
  std::shared_ptr<RunsTable> table;

  [[nodiscard]] std::size_t finished_count() const noexcept;
  [[nodiscard]] bool complete() const noexcept { return finished_count() == finished.size(); }
  [[nodiscard]] std::size_t size() const noexcept { return finished.size(); }
  [[nodiscard]] const std::vector<io::Node>& inputs_of(std::size_t run) const { return inputs[run / runs_per_input]; }
  // Run `run`'s kept measures.
  [[nodiscard]] std::span<const double> row(std::size_t run) const {
    return {values.data() + run * kept.size(), kept.size()};
  }
  // Where measure `name` is in row(), or kept.size() when it is not kept.
  [[nodiscard]] std::size_t kept_index(std::string_view name) const;
  // Every run's value of kept measure `k` (kept_index).
  [[nodiscard]] std::vector<double> column(std::size_t k) const;
  // Adds a finished run with every measure (a search's, kept in memory).
  void append(std::vector<io::Node> run_inputs, EndReason end, std::span<const double> measure_values);
};

// Every run of the study, none finished yet; with `streamed`, runs.csv is
// written as they finish (`table`).
StudyResults unfinished_results(const StudySpec& spec, bool streamed = true);

// No runs yet, every measure kept in memory and none streamed: a search's,
// whose runs are known only as it goes (studies/optimisation.hpp).
StudyResults in_memory_results();

// Run `run` finished with `row` (every measure): kept, and its row written.
void record_run(StudyResults& r, std::size_t run, const StudyRow& row);

// The scenario of run `index` (from 0) of the study, whose varied values
// are `inputs`: the base edited by [set], a compare study's model variant
// and configuration, and the varied keys. Throws io::InputError naming the
// run when it is invalid.
io::LoadedScenario load_run(const StudySpec& spec, const BaseScenario& base, const std::vector<io::Node>& inputs,
                            std::size_t index);

// Run `index` (from 0) of the study, whose varied values are `inputs`.
// Throws io::InputError naming the run when its scenario is invalid.
StudyRow run_of_study(const StudySpec& spec, const BaseScenario& base, const std::vector<io::Node>& inputs,
                      std::size_t index, std::stop_token stop = {});

// Runs every run of `r` not yet finished, on `threads` workers, until done or
// `stop` is requested. `done(finished)` is called (serialised) after each run
// with the number of runs finished in all.
void run_study(const StudySpec& spec, const BaseScenario& base, unsigned threads, StudyResults& r,
               std::stop_token stop = {}, const std::function<void(std::size_t finished)>& done = {});

// Every run of the study, as above from none finished.
StudyResults run_study(const StudySpec& spec, const BaseScenario& base, unsigned threads,
                       const std::function<void(std::size_t finished)>& done = {});

// Marks the runs that `dir`/runs.csv holds finished, with their values.
// Throws io::InputError when the directory is not this study's (its
// study.resolved.toml differs) or a row is not one this study makes.
void read_finished_runs(const std::filesystem::path& dir, const StudySpec& spec, const BaseScenario& base,
                        StudyResults& r);

// The two halves of read_finished_runs, for the searches (optimisation and
// calibration), whose runs are known only once read: throws io::InputError
// unless `dir`/study.resolved.toml is this study's; …
void check_resumed_study(const std::filesystem::path& dir, const StudySpec& spec, const BaseScenario& base);
// … marks the rows of the runs table `file` finished, each row's inputs
// checked against those `r` holds for its run number.
void read_runs_table(const std::filesystem::path& file, const StudySpec& spec, StudyResults& r);
// The rows of a table of numbers a search wrote (empty cells NaN), once its
// header is `header`. Throws io::InputError naming file, line and cell.
std::vector<std::vector<double>> read_number_table(const std::filesystem::path& file, const std::string& header);
// Throws the io::InputError of a resumed directory's file at `line` (from 1; 0: the file).
[[noreturn]] void resume_error(const std::filesystem::path& file, int line, std::string problem, std::string expected);

// The shortest text that reads back to the same double; empty for NaN.
std::string number_text(double x);
// A CSV cell, RFC 4180: quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& s);

// A varied value as a cell: strings without their TOML quotes ("60 mph").
std::string input_text(const io::Node& n);

// runs.csv's header line, and its rows, each as a line without its break.
std::string runs_header(const StudySpec& spec);
void read_runs_lines(const StudySpec& spec, const StudyResults& r, const std::function<void(std::string_view)>& line);
std::string runs_csv(const StudySpec& spec, const StudyResults& r);
// A row of runs.csv up to and including the comma before the end reason; …
std::string row_start(const StudyResults& r, std::size_t run);
// … and the end reason and measures after it, read back (line from 1, for errors).
StudyRow parse_row(std::string_view rest, std::size_t measures, const std::filesystem::path& file, int line);
// Of every kept measure.
std::string statistics_csv(const StudyResults& r);
// Needs spec.overrun_limit.
std::string overrun_csv(const StudySpec& spec, const StudyResults& r);

// Sensitivity studies, per measure and key: Morris μ, μ*, σ and the number
// of effects (in the measure's unit per low-to-high range of the key), or the
// tornado's value at low, at high, at the base and the swing.
std::string sensitivity_csv(const StudySpec& spec, const StudyResults& r);

// Writes the files above; `resume` is the command that resumes an incomplete study.
void write_study(const std::filesystem::path& dir, bool force, const StudySpec& spec, const BaseScenario& base,
                 const StudyResults& r, const std::string& resume = {});

}  // namespace labrador::studies
