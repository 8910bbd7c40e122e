// studies/optimisation.hpp — the best values of a study's keys within bounds.
//
// Each [[vary]] key has bounds (min, max in its unit); the search works in
// the unit cube, so every method sees variables of the same scale. An
// evaluation is a run of the base scenario with the keys at a point, made and
// summarised exactly as a grid study's run (studies/study_run.hpp), so every
// measure of runs.csv can be an objective or a constraint.
//
// One objective: an NLopt derivative-free method (Method: DIRECT-L by
// default, deterministic; CRS2 and ISRES seeded; COBYLA, BOBYQA, Nelder–Mead
// local from `start`). Several: pagmo's NSGA-II, seeded, each generation's
// offspring run together on the thread pool (studies/optimisation_nsga2.hpp).
//
// Constraints are a penalty, the same for every method: an evaluation's
// value is its objective plus `penalty` × Σ relative violation (by how much
// of |limit| a measure is past it). NLopt's DIRECT, BOBYQA, Nelder–Mead and
// CRS2 and pagmo's NSGA-II take no constraints, and the measures constrained
// (sand used, longest lock) are step-like in the keys, which a method that
// models the constraint linearly (COBYLA) handles no better. The best point
// and the front are chosen among feasible evaluations only, so the penalty
// steers the search but never decides the answer.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "io/scenario_loader.hpp"
#include "studies/optimisation_resume.hpp"
#include "studies/study_run.hpp"
#include "studies/study_spec.hpp"

namespace labrador::studies {

struct OptimisationResult {
  StudyResults runs;                            // every evaluation in order (runs.csv)
  std::vector<std::vector<double>> x;           // per evaluation: the keys' values in their units
  std::vector<std::vector<double>> objectives;  // per evaluation: each objective's value, to minimise
  std::vector<double> violation;                // per evaluation: Σ relative constraint violation (0: feasible)
  std::size_t best = 0;                         // the best feasible evaluation (or least infeasible)
  std::vector<std::size_t> pareto;              // several objectives: the feasible non-dominated evaluations
  bool complete = true;                         // false: stopped (SearchControl) before the search ended
};

// What an interrupted optimisation evaluated (studies/optimisation_resume.hpp).
using SavedRuns = SavedEvaluations<StudyRow>;

// Points in the unit cube → each point's penalised objective values (to minimise).
using Evaluate = std::function<std::vector<std::vector<double>>(const std::vector<std::vector<double>>& points)>;

// Runs the search, answering the points `saved` holds from it. Stopped, it
// returns what was evaluated (none may be) and the best so far, complete =
// false. Throws io::InputError when a run's scenario is invalid.
OptimisationResult optimise(const StudySpec& spec, const BaseScenario& base, unsigned threads,
                            const SearchControl& control = {}, const SavedRuns& saved = {});

// The evaluations an interrupted run of this study wrote into `dir`
// (evaluations.csv for the keys' bits, runs.csv for the measures). Throws
// io::InputError when `dir` is not this study's or a row does not match.
SavedRuns read_saved_evaluations(const std::filesystem::path& dir, const StudySpec& spec, const BaseScenario& base);

// The objective value minimised for `o` given its measure: m, −m or |m − target|.
double objective_value(const Objective& o, double measure);

// Indices of the points not dominated by another (all values minimised), among those `keep`s.
std::vector<std::size_t> non_dominated(const std::vector<std::vector<double>>& values, const std::vector<bool>& keep);

// ",KEY [UNIT]" for each key: the key columns of a search's tables.
std::string key_header(const StudySpec& spec);

// The base with the study's `set` and the keys at x (in their units), loaded.
io::LoadedScenario load_point(const StudySpec& spec, const BaseScenario& base, const std::vector<double>& x);
// … as a scenario file that labrador run reads as it is.
std::string point_scenario_toml(const StudySpec& spec, const BaseScenario& base, const std::vector<double>& x);

// Writes runs.csv, evaluations.csv, best.csv, best.toml, pareto.csv (several
// objectives), the report and study.resolved.toml into `dir`
// (io/output_directory.hpp); stopped, the history, best_so_far.csv and
// best_so_far.toml, and INCOMPLETE naming `resume`, the command that goes on.
void write_optimisation(const std::filesystem::path& dir, bool force, const StudySpec& spec, const BaseScenario& base,
                        const OptimisationResult& r, const std::string& resume = {});

// One line for the terminal: evaluations, the best values and objective.
std::string optimisation_summary(const StudySpec& spec, const OptimisationResult& r);

}  // namespace labrador::studies
