// studies/calibration.hpp — keys of a scenario fitted to a measured run.
//
// The measured run is a CSV (SI units) of time and the signals named by the
// study's [[signal]] tables. Each evaluation runs the base scenario with the
// keys at a point, recording its time series, and interpolates each
// simulated signal linearly onto the measured times (holding its last value
// after the train has stopped). The residuals r_i = (simulated − measured)/σ
// of every finite measured value are minimised in the least-squares sense by
// Levenberg–Marquardt (Marquardt 1963, with his scaling of the damping by
// diag JᵀJ), the keys scaled to the unit interval by their bounds and kept
// within them; J by central differences of 10⁻³ of each range, its runs in
// parallel. At the optimum the covariance of the keys is s² (JᵀJ)⁻¹ with
// s² = Σ r²/(n − p), the residual variance, J in the keys' units.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "studies/optimisation_resume.hpp"
#include "studies/study_spec.hpp"

namespace labrador::studies {

struct MeasuredRun {
  std::vector<double> time;                  // [s]
  std::vector<std::vector<double>> signals;  // per [[signal]], per time; NaN where the cell is empty
};

// Reads the columns the settings name. Throws io::InputError naming file, line and column.
MeasuredRun read_measured_run(const std::filesystem::path& file, const CalibrationSettings& settings);
// The same from the file's text (a built-in study's measured run), `file` naming it in errors.
MeasuredRun parse_measured_run(std::string_view text, const std::filesystem::path& file,
                               const CalibrationSettings& settings);

struct CalibrationResult {
  MeasuredRun measured;
  std::vector<double> start;                   // per key, in its unit
  std::vector<double> fitted;                  // per key, in its unit
  std::vector<double> standard_error;          // per key: √ of the covariance's diagonal
  std::vector<std::vector<double>> simulated;  // at the fit, per signal, per measured time
  std::vector<double> rms;                     // per signal: RMS of simulated − measured, in the signal's unit
  double sum_of_squares = 0.0;                 // Σ r² (r divided by σ) at the fit
  double residual_variance = 0.0;              // s² = Σ r²/(n − p)
  std::size_t points = 0;                      // n, the measured values fitted
  std::size_t iterations = 0;
  // The history, per run in order: the keys (in their units), Σ r², and the
  // simulated signals (per signal, per measured time).
  std::vector<std::vector<double>> evaluated;
  std::vector<double> evaluated_sum_of_squares;
  std::vector<std::vector<std::vector<double>>> evaluated_traces;
  // false: stopped (SearchControl); `fitted` is the best point so far and
  // nothing else of the fit is set.
  bool complete = true;
};

// Per point: each signal at the measured times (studies/optimisation_resume.hpp).
using SavedTraces = SavedEvaluations<std::vector<std::vector<double>>>;

// Fits the keys, answering the points `saved` holds from it; stopped, it
// returns the history and the best point so far, complete = false.
CalibrationResult calibrate(const StudySpec& spec, const BaseScenario& base, const MeasuredRun& measured,
                            unsigned threads, const SearchControl& control = {}, const SavedTraces& saved = {});

// The runs an interrupted calibration wrote into `dir` (evaluations.csv,
// evaluated_traces.csv). Throws io::InputError when `dir` is not this
// study's or its rows are not those of `measured`'s times.
SavedTraces read_saved_traces(const std::filesystem::path& dir, const StudySpec& spec, const BaseScenario& base,
                              const MeasuredRun& measured);

// Writes fit.csv, residual.csv, traces.csv, best.toml (the base with the
// fitted values), the history (evaluations.csv, evaluated_traces.csv) and
// study.resolved.toml into `dir` (io/output_directory.hpp); stopped, the
// history, best_so_far.toml and INCOMPLETE naming `resume`, the command that goes on.
void write_calibration(const std::filesystem::path& dir, bool force, const StudySpec& spec, const BaseScenario& base,
                       const CalibrationResult& r, const std::string& resume = {});

// One line for the terminal: fitted values ± standard errors and the RMS residuals.
std::string calibration_summary(const StudySpec& spec, const CalibrationResult& r);

}  // namespace labrador::studies
