// studies/study_spec.hpp — a study: a base scenario and what varies.
//
// A study file (docs/studies.md) names a base scenario and the keys that
// vary between its runs. Each run is the base document with a list of
// assignments (io/document_edit.hpp) — the same edit as `labrador run --set`
// — so every varied value is checked by the scenario reader as if written in
// the file. Kinds:
//   grid         listed or ranged values per key; the cartesian product of
//                the keys, or the keys zipped (the i-th value of each);
//   monte_carlo  `samples` runs, each key drawn from its distribution
//                (studies/sampling.hpp) from (seed, run, key) alone;
//   optimisation keys within bounds chosen to minimise or maximise measures
//                of the run under constraints (studies/optimisation.hpp);
//   calibration  keys fitted to a measured run by least squares
//                (studies/calibration.hpp);
//   sensitivity  each key between `low` and `high` (or over listed values),
//                one at a time or on Morris trajectories
//                (studies/sensitivity.hpp);
//   compare      named configurations (and model variants) each run on the
//                same Monte Carlo draws of the varied keys, compared in pairs
//                against a baseline (studies/compare.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/document.hpp"
#include "io/document_edit.hpp"
#include "io/input_error.hpp"
#include "studies/sampling.hpp"
#include "studies/sensitivity.hpp"

namespace labrador::studies {

enum class StudyKind { grid, monte_carlo, optimisation, calibration, sensitivity, compare };
enum class SensitivityMethod { morris, one_at_a_time };
enum class Combine { product, zip };

struct StudyVariable {
  std::string key;                // dotted key path of the scenario
  std::vector<std::string> also;  // more keys given the same value (a patch's `to` and the next one's `from`)
  std::string unit;               // appended to each number drawn or ranged ("m": "250.5 m"); empty: bare number
  std::vector<io::Node> values;   // grid: the values; monte_carlo choice: the choices
  Distribution distribution;      // monte_carlo; sensitivity: low (a) and high (b) unless `values`
  std::optional<double> base;     // sensitivity one_at_a_time: the others' value (default midway)
  double lower = 0.0;             // optimisation, calibration: bounds, in `unit`
  double upper = 0.0;
  std::optional<double> start;  // where a local method or the fit starts (default: mid-range)
  io::Origin origin;            // where the study file writes `key`: problems of the key in a run point there
};

// One objective of an optimisation: a measure (summary_measures.hpp) to
// minimise, maximise, or bring to a target (minimising |measure − target|).
enum class Sense { minimise, maximise, target };
struct Objective {
  std::string measure;
  Sense sense = Sense::minimise;
  double target = 0.0;
};

// measure ≤ at_most and/or measure ≥ at_least.
struct Constraint {
  std::string measure;
  std::optional<double> at_most;
  std::optional<double> at_least;
};

// NLopt's derivative-free methods (one objective) and pagmo's NSGA-II (several).
enum class Method { direct, crs2, isres, cobyla, bobyqa, nelder_mead, nsga2 };

struct OptimisationSettings {
  Method method = Method::direct;     // default: direct for one objective, nsga2 for several
  std::size_t max_evaluations = 100;  // NLopt methods
  double tolerance = 1e-3;            // NLopt: relative change of x or f that stops a local method
  std::size_t population = 16;        // nsga2: a multiple of 4, ≥ 8
  std::size_t generations = 10;       // nsga2
  double penalty = 1e4;               // objective units per unit of relative constraint violation
  std::vector<Objective> objectives;
  std::vector<Constraint> constraints;
};

// A signal of the measured run against a recorded signal of the simulation.
struct CalibrationSignal {
  std::string column;     // in the measured CSV, SI units
  std::string simulated;  // a recorded column ("speed", "ws1.angular_speed") or "distance" (from the start)
  double sigma = 1.0;     // measurement standard deviation: residuals are divided by it
};

struct CalibrationSettings {
  std::string measured;  // the measured run's CSV, relative to the study file
  std::string time_column = "time";
  std::size_t max_iterations = 30;
  std::vector<CalibrationSignal> signals;
};

// A compare study's configuration or model variant: a name and the keys it
// sets, applied after [set] (a variant first, then the configuration).
struct NamedSettings {
  std::string name;
  std::vector<io::Assignment> set;
};

struct StudySpec {
  std::string name;
  std::string base;  // the base scenario as written: a file (relative to the study file) or a library name
  StudyKind kind = StudyKind::grid;
  Combine combine = Combine::product;
  std::size_t samples = 0;  // monte_carlo
  std::uint64_t seed = 1;
  bool latin_hypercube = false;
  SensitivityMethod method = SensitivityMethod::morris;  // sensitivity
  std::size_t trajectories = 10;                         // Morris r
  std::size_t levels = 4;                                // Morris p (even)
  std::optional<double> overrun_limit;  // stopping distance [m] whose exceedance probability is estimated
  std::vector<io::Assignment> set;      // fixed changes to the base, applied to every run first
  std::vector<StudyVariable> variables;
  OptimisationSettings optimisation;          // optimisation
  CalibrationSettings calibration;            // calibration
  std::vector<NamedSettings> configurations;  // compare: what is compared
  std::size_t baseline = 0;                   // compare: the configuration the others are compared with
  // compare: the model's own uncertain choices; none given: one, the model as the base has it.
  std::vector<NamedSettings> model_variants;
  // The key that sets the number of runs (`samples`, `vary[1].step`, …) and
  // where it is written, for the messages of the limits (studies/study_limits.hpp).
  io::InputProblem runs_set_by;
};

// Where run `run` (from 0) of a compare study sits: draw k of every
// configuration and model variant are consecutive runs, so a study stopped
// early has as many draws of each.
struct CompareCell {
  std::size_t configuration = 0;
  std::size_t model_variant = 0;
  std::size_t draw = 0;
};
CompareCell compare_cell(const StudySpec& spec, std::size_t run);
// A compare study's runs of one draw: configurations × model variants.
std::size_t cells_per_draw(const StudySpec& spec);
// The keys of model variant `model_variant` that configuration
// `configuration` sets itself: in that cell the configuration's value is run
// (it is applied after the variant), as the verdict says (docs/compare.md).
std::vector<std::string> keys_kept_by_configuration(const StudySpec& spec, std::size_t configuration,
                                                    std::size_t model_variant);
// Whether keys `a` and `b` set one value: equal, or one a table or an array holding the other.
bool same_key(std::string_view a, std::string_view b);

// The base scenario's document and where it came from.
struct BaseScenario {
  io::Node document;
  std::string source;
};

// Reads a study file (TOML). Throws io::InputError naming file:line, key and
// what was expected.
StudySpec read_study_file(const std::filesystem::path& path);
StudySpec read_study_text(std::string_view toml, const std::string& source);

// `base` as a file beside the study file, else as a built-in scenario by its
// `labrador list` name ("class158-leaf-patch", "default", "validation/ideal-stop").
BaseScenario find_base_scenario(const std::string& base, const std::filesystem::path& study_dir);
// The built-in scenario of that `labrador list` name alone (a server reads no
// files); nullopt when there is none.
std::optional<BaseScenario> builtin_base_scenario(const std::string& name);

// An optimised or fitted key's start: `start`, else the middle of its bounds.
double start_value(const StudyVariable& v);

// x rounded to 15 significant digits, so that a computed grid value is the
// one written by hand (0.02 + 2 × 0.02 is 0.06, not 0.06000000000000001).
double round15(double x);

// x as a value of the scenario: a number, or "<x> <unit>" when `unit` is given.
io::Node unit_value(double x, const std::string& unit);

// A sensitivity study's points in [0, 1]^k (studies/sensitivity.hpp).
SensitivityDesign sensitivity_design(const StudySpec& spec);

// The varied values of every run: runs[i][j] is variable j's value in run i.
std::vector<std::vector<io::Node>> study_values(const StudySpec& spec);
// The same, once per point of the design: a compare study's draw, whose
// values every configuration and model variant run with (study_values
// repeats each for its cells_per_draw runs); any other study's run.
std::vector<std::vector<io::Node>> study_points(const StudySpec& spec);

// The study with every default written out (seed, samples, combine, …): study.resolved.toml.
std::string resolved_study_toml(const StudySpec& spec, const std::string& base_source);

}  // namespace labrador::studies
