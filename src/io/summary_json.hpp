// io/summary_json.hpp — a run's summary as JSON (summary.json), written by
// walking RunSummary's field list (simulation/summary.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include "simulation/summary.hpp"

namespace labrador::io {

// Every field under its key; indices 1-based; optional fields only when set.
[[nodiscard]] nlohmann::json summary_json(const RunSummary& s);

}  // namespace labrador::io
