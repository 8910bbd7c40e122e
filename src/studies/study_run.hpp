// studies/study_run.hpp — running a study and writing what it found.
//
// Each run is the base document edited by the study's fixed `set` keys and
// then by its own varied values (io/document_edit.hpp), read and compiled
// like any scenario, run and summarised. Runs go over the thread pool
// (studies/batch.hpp); each is a function of its index alone, so the table
// is bit-identical with any number of threads.
//
// A study writes into a new directory, atomically (io/results.hpp):
//   runs.csv            a row per run: run number, varied keys, end reason,
//                       every measure of the summary (studies/summary_measures.hpp)
//   statistics.csv      per measure: count, mean, standard deviation,
//                       percentiles 5, 50, 95, 99
//   overrun.csv         with overrun_limit: P(stopping distance > limit) with
//                       its Wilson 95 % interval after 10, 20, 50, 100, … runs
//                       and all of them (the last row)
//   study.resolved.toml the study with every default written out
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "simulation/run.hpp"
#include "studies/study_spec.hpp"

namespace labrador::studies {

struct StudyResults {
  std::vector<std::string> measures;        // column names (summary_measures.hpp)
  std::vector<std::vector<io::Node>> inputs;  // per run, the varied values
  std::vector<EndReason> ends;              // per run
  std::vector<std::vector<double>> values;  // per run, in the order of `measures`
};

// Runs every run of the study. `done(finished)` is called (serialised) after each.
// Throws io::InputError naming the run when a run's scenario is invalid.
StudyResults run_study(const StudySpec& spec, const BaseScenario& base, unsigned threads,
                       const std::function<void(std::size_t finished)>& done = {});

std::string runs_csv(const StudySpec& spec, const StudyResults& r);
std::string statistics_csv(const StudyResults& r);
// Needs spec.overrun_limit.
std::string overrun_csv(const StudySpec& spec, const StudyResults& r);

void write_study(const std::filesystem::path& dir, bool force, const StudySpec& spec, const BaseScenario& base,
                 const StudyResults& r);

}  // namespace labrador::studies
