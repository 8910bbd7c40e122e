// io/results.hpp — what `labrador run` writes: timeseries.csv, summary.json and
// the resolved scenario, by the rules of io/output_directory.hpp: a killed run
// leaves no partial output and `--force` replaces only what labrador wrote.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/output_directory.hpp"
#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"

namespace labrador::io {

// Stopping distance and time, decelerations, energies, per-wheelset slide.
nlohmann::json run_summary(const LoadedScenario& s, const RunResult& r);

void write_timeseries_csv(const Recorder& rec, std::ostream& out);

// Writes all results into `dir` (io/output_directory.hpp).
void write_results(const std::filesystem::path& dir, bool force, const LoadedScenario& s, const RunResult& r);

// The one-screen summary printed by `labrador run`.
std::string summary_text(const LoadedScenario& s, const RunResult& r);

}  // namespace labrador::io
