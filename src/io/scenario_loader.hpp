// io/scenario_loader.hpp — scenario files → validated Scenario and compiled Model.
//
// Reading order: the train preset named by `train.preset` (a file of the
// built-in scenario library), then the scenario file's keys over it, then
// `train.all_vehicles` over every vehicle, then `train.units` repeats the
// vehicles as coupled units. Everything is checked strictly; every problem is
// reported with file:line:column, key, value and expectation (InputError).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "simulation/model.hpp"
#include "simulation/scenario.hpp"

namespace labrador::io {

struct LoadedScenario {
  std::string source;  // file path, or "built-in default scenario"
  Scenario scenario;   // resolved: presets expanded, defaults filled, SI
  Model model;
};

LoadedScenario load_scenario_file(const std::filesystem::path& path);
LoadedScenario load_scenario_text(std::string_view text, const std::string& source_name);
LoadedScenario load_default_scenario();

// The resolved scenario as TOML (SI values); reading it back reproduces it.
std::string resolved_scenario_toml(const Scenario& scenario, const std::string& source);

std::vector<std::string> preset_names();

}  // namespace labrador::io
