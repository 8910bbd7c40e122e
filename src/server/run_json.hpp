// server/run_json.hpp — what the API sends about a run (docs/workbench.md):
// its status with progress, summary and event log; the time series it was
// asked for; the files `labrador run` would have written.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "server/run_store.hpp"

namespace labrador::server {

// {"id","label","status","progress","summary"?,"events","error"?}: summary
// (summary.json's document) and events once the run has finished.
nlohmann::json run_json(const Run& run);

// The columns `names` selects (comma-separated patterns, the syntax of
// simulation.outputs) as {"time","position","signals":[{"name","unit","values"}]},
// values exactly as recorded (shortest round-trip text). Throws RequestError:
// 400 for an unknown or unrecorded signal, 409 before the run has finished.
std::string signals_json(const Run& run, std::string_view names);

// The names a run's files may be downloaded under; nothing else is served.
inline constexpr std::string_view download_names[] = {"scenario.toml", "scenario.json", "timeseries.csv",
                                                      "timeseries.h5", "summary.json",  "events.csv"};

// The file `name` of a finished run, generated from the typed result (the
// same writers as `labrador run`), or nullopt for a name not in
// download_names. timeseries.h5 is written to a temporary file in `scratch`
// (the server's results directory) and removed once read. Throws RequestError.
std::optional<std::string> download(const Run& run, std::string_view name, const std::filesystem::path& scratch);

}  // namespace labrador::server
