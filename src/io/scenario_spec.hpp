// io/scenario_spec.hpp — a scenario as written, before the train is set up.
//
// A file may describe its train by conveniences rather than car by car:
//   train.preset        a built-in train (scenarios/presets/), read first;
//                       the file's other train keys then change it key by key
//   train.units         the vehicles, and the Davis coefficients, are one unit
//                       of so many coupled units
//   train.all_vehicles  vehicle keys applied to every vehicle of the train
//   [[train.overrides]] vehicle keys applied to the vehicles one selector picks:
//                       vehicle = N (Nth of the whole train, from 1 at the
//                       front), unit_vehicle = N (Nth of every unit) or
//                       vehicle_name = "…" (every vehicle of that name)
// expand() applies them in that order — preset, the file's train keys, units,
// all_vehicles, overrides in the order written — and gives the Scenario.
// What the file changes on top of a filled struct is kept as a document
// (io/document.hpp) and read over that struct with the same field-list reader
// (io/document_reader.hpp), so every key is checked as strictly as anywhere.
//
// Ambiguous combinations are errors that say what to write instead:
// `train.vehicles` with `train.preset` (the preset's cars would be replaced:
// change them with overrides), an override with no selector or two, or one
// whose selector picks no vehicle, or that changes nothing.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/fields.hpp"
#include "io/document.hpp"
#include "io/input_error.hpp"
#include "simulation/scenario.hpp"

namespace labrador::io {

// Vehicle keys for the vehicles one selector picks.
struct VehicleOverride {
  int vehicle = 0;           // 1-based position in the whole train (0: not used)
  int unit_vehicle = 0;      // 1-based position in every unit (0: not used)
  std::string vehicle_name;  // every vehicle of this name (empty: not used)
  Node keys;                 // the vehicle keys to apply (a partial vehicle table)
};

struct TrainSpec {
  std::string preset;  // empty: no preset
  int units = 1;
  Node all_vehicles;  // a partial vehicle table; null: none
  std::vector<VehicleOverride> overrides;
  Node keys;  // the file's own train keys (vehicles, davis, …), read over the preset's
};

struct ScenarioSpec {
  Scenario scenario;  // every key but the train's; its train is built by expand()
  TrainSpec train;
};

// The built-in presets, as choices of `train.preset`.
std::span<const Choice<std::string>> preset_choices();

inline constexpr int max_units = 100;
inline constexpr int max_vehicle_index = 10000;

template <class V>
void visit(V& v, VehicleOverride& o) {
  constexpr std::string_view src = "labrador";
  v.integer(o.vehicle,
            {"vehicle", Dimension::dimensionless,
             "Selector: the vehicle at this position of the whole train, from 1 at the front (0: unused)", src},
            1, max_vehicle_index);
  v.integer(o.unit_vehicle,
            {"unit_vehicle", Dimension::dimensionless,
             "Selector: the vehicle at this position of every unit, from 1 (0: unused)", src},
            1, max_vehicle_index);
  v.text(o.vehicle_name, {"vehicle_name", Dimension::dimensionless, "Selector: every vehicle of this name", src});
  v.template overlay_here<VehicleParams>(
      o.keys, {"<vehicle key>", Dimension::dimensionless,
               "Any key of train.vehicles[] (e.g. sander.wheelsets): its value for the selected vehicles", src});
  const int selectors = (o.vehicle != 0) + (o.unit_vehicle != 0) + !o.vehicle_name.empty();
  v.check(selectors == 1, "vehicle",
          "exactly one selector: vehicle = N (Nth vehicle of the train), unit_vehicle = N (Nth vehicle of every "
          "unit) or vehicle_name = \"…\"; write one [[train.overrides]] entry per selector");
  v.check(!o.keys.members.empty(), "vehicle", "vehicle keys to change besides the selector (e.g. mass = \"40 t\")");
}

template <class V>
void visit(V& v, TrainSpec& t) {
  constexpr std::string_view src = "labrador";
  v.choice(t.preset, {"preset", Dimension::dimensionless, "Built-in train read first (scenarios/presets/)", src},
           preset_choices());
  v.integer(t.units,
            {"units", Dimension::dimensionless,
             "Coupled units: the vehicles and the Davis coefficients given are per unit", src},
            1, max_units);
  v.template overlay<VehicleParams>(t.all_vehicles, {"all_vehicles", Dimension::dimensionless,
                                                     "Vehicle keys applied to every vehicle, after units", src});
  v.table_list(t.overrides, {"overrides", Dimension::dimensionless,
                             "Vehicle keys for some vehicles, after all_vehicles, in the order written", src});
  v.template overlay_here<TrainParams>(t.keys, {"", Dimension::dimensionless, "", ""});
}

template <class V>
void visit(V& v, ScenarioSpec& s) {
  visit_scenario(v, s.scenario, s.train);
}

// Where the expanded train's vehicle keys were written, so that a problem
// compile() finds in a vehicle points at its line: for each vehicle, the
// overlays applied to it in order (train.all_vehicles, then the overrides
// that selected it), which point into the spec.
struct TrainSources {
  std::vector<std::vector<const Node*>> overlays;
};

// The Scenario the spec describes; problems are added to `problems` (the
// scenario is then incomplete: compile() may only look for more problems).
Scenario expand(const ScenarioSpec& spec, std::vector<InputProblem>& problems, TrainSources* sources = nullptr);

}  // namespace labrador::io
