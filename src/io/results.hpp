// io/results.hpp — what `labrador run` writes: the time series (timeseries.csv
// or timeseries.h5, as simulation.format says), events.csv, summary.json and
// the resolved scenario, into a temporary directory renamed into place, so an
// interrupted or failed run leaves no partial output and an existing
// non-empty directory is never overwritten unless asked (`--force`).
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <vector>
#include <string>

#include <nlohmann/json.hpp>

#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"
#include "simulation/summary.hpp"

namespace labrador::io {

// summary.json: the run's summary (io/summary_json.hpp) with the scenario's
// name and the file it was read from.
nlohmann::json summary_document(const LoadedScenario& s, const RunSummary& summary);

// A directory that cannot be written, or one that exists and is not empty.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Checks that `dir` may be written (before running, so bad output paths fail
// fast). Throws OutputError.
void check_output_directory(const std::filesystem::path& dir, bool force);

// A file of an output directory: its name and what writes it, into a stream
// or, for a writer that must seek in its file (HDF5), at a path.
struct OutputFile {
  std::string name;
  std::function<void(std::ostream&)> write;
  std::function<void(const std::filesystem::path&)> write_at = {};
};

// Writes `files` into `dir` atomically: into a temporary sibling directory,
// renamed into place only when every file is complete. Throws OutputError.
void write_directory(const std::filesystem::path& dir, bool force, const std::vector<OutputFile>& files);

// Writes all results into `dir` atomically (temporary sibling, then rename).
void write_results(const std::filesystem::path& dir, bool force, const LoadedScenario& s, const RunResult& r,
                   const RunSummary& summary);

// The one-screen summary printed by `labrador run`.
std::string summary_text(const LoadedScenario& s, const RunSummary& summary);

}  // namespace labrador::io
