// io/scenario_loader.hpp — scenario files → validated Scenario and compiled Model.
//
// The reading pipeline, the same for every syntax (docs/architecture.md):
//   text ─ TOML or JSON parser ─→ document tree (io/document.hpp)
//        ─ field-list reader ─→ ScenarioSpec (io/scenario_spec.hpp)
//        ─ expand (preset, units, all_vehicles, overrides) ─→ Scenario
//        ─ compile ─→ Model.
// Everything is checked strictly; every problem is reported with where it
// came from (file:line:column for TOML; the JSON path for JSON), key, value
// and expectation (InputError). The problems of reading — syntax aside — are
// collected over the whole file and reported together (unknown keys, types,
// units, ranges, cross-field rules, the train's set-up), and after them those
// compile finds (segments, names of conditions and signals, resource limits),
// each at the line that wrote the value — for a vehicle's key, the override
// or all_vehicles that set it — except where one follows from a value already
// reported, or no train could be set up. A scenario must name its train
// (train.preset or [[train.vehicles]]). A valid scenario may still carry
// warnings (io/scenario_warnings.hpp).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/document.hpp"
#include "io/document_edit.hpp"
#include "io/input_error.hpp"
#include "simulation/model.hpp"
#include "simulation/scenario.hpp"
#include "simulation/summary.hpp"

namespace labrador::io {

struct LoadedScenario {
  std::string source;  // file path, or "built-in default scenario"
  Scenario scenario;   // resolved: presets expanded, defaults filled, SI
  Model model;
  std::vector<InputProblem> warnings;  // unusual values, used as given (io/scenario_warnings.hpp)
};

// What it holds on the heap (core/heap_bytes.hpp): its scenario, model and warnings.
[[nodiscard]] std::size_t heap_bytes(const LoadedScenario& loaded) noexcept;

// The warnings as RunSummary lists them (summary.json).
std::vector<WarningSummary> warning_summaries(const LoadedScenario& loaded);

// A file ending in .json is read as JSON, any other as TOML; `edits`
// (io/document_edit.hpp: --set, a study's run) change its document first.
LoadedScenario load_scenario_file(const std::filesystem::path& path, const std::vector<Assignment>& edits = {});
LoadedScenario load_scenario_text(std::string_view toml, const std::string& source_name,
                                  const std::vector<Assignment>& edits = {});
LoadedScenario load_scenario_json(std::string_view json, const std::string& source_name);
LoadedScenario load_default_scenario(const std::vector<Assignment>& edits = {});

// The steps of load_scenario_file apart, for a study that edits one document
// many times: the file's document tree, then a Scenario and Model from a tree.
Node read_scenario_document(const std::filesystem::path& path);
Node default_scenario_document();
LoadedScenario load_scenario_document(const Node& root, const std::string& source);

// The resolved scenario (SI values), self-contained: the built-in adhesion
// conditions that segments name are listed in adhesion_conditions. Reading
// either text back gives the identical Model.
std::string resolved_scenario_toml(const Scenario& scenario, const std::string& source);
std::string resolved_scenario_json(const Scenario& scenario);

std::vector<std::string> preset_names();

}  // namespace labrador::io
