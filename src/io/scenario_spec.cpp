#include "io/scenario_spec.hpp"

#include <algorithm>

#include "io/document_reader.hpp"
#include "io/embedded_files.hpp"
#include "io/toml_document.hpp"

namespace labrador::io {
namespace {

constexpr std::string_view preset_dir = "presets/";

std::string quoted_list(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "\"" : ", \"") + n + "\"";
  return s;
}

// The preset's train: its file's [train] table read over the defaults.
TrainParams preset_train(const std::string& name, std::vector<InputProblem>& problems) {
  TrainParams train;
  const auto text = find_embedded_file(std::string(preset_dir) + name + ".toml");
  if (!text) return train;  // not a choice of train.preset: already reported
  const Node root = parse_toml_document(*text, "scenarios/presets/" + name + ".toml (built in)");
  if (const Node* t = root.find("train"); t && t->is_table()) read_table(*t, "train", train, problems);
  return train;
}

// Reads `overlay` over each vehicle of `picked`. A problem of the overlay is
// reported once, not once per vehicle; one that only a later vehicle has (a
// cross-field check with that vehicle's own values) is still reported,
// naming the vehicle.
void apply_overlay(const Node& overlay, const std::string& path, const std::vector<std::size_t>& picked,
                   std::vector<VehicleParams>& vehicles, std::vector<InputProblem>& problems) {
  std::vector<std::string> first;
  for (std::size_t k = 0; k < picked.size(); ++k) {
    const std::size_t i = picked[k];
    std::vector<InputProblem> found;
    read_table(overlay, path, vehicles[i], found);
    for (InputProblem& p : found) {
      if (std::find(first.begin(), first.end(), p.message()) != first.end()) continue;
      if (k == 0) {
        first.push_back(p.message());
      } else {
        p.problem = "applied to train.vehicles[" + std::to_string(i) + "]";
      }
      problems.push_back(std::move(p));
    }
  }
}

// The vehicles an override selects; none (with a problem) if it selects none.
std::vector<std::size_t> selected(const VehicleOverride& o, const std::string& path, std::size_t unit_size,
                                  const std::vector<VehicleParams>& vehicles, std::vector<InputProblem>& problems) {
  std::vector<std::size_t> picked;
  const auto fail = [&](const std::string& key, std::string value, const std::string& expected) {
    InputProblem p = problem_at(o.keys.find(key), o.keys, path + "." + key, expected);
    p.value = std::move(value);
    p.problem = "selects no vehicle";
    problems.push_back(std::move(p));
  };
  if (o.vehicle != 0) {
    if (static_cast<std::size_t>(o.vehicle) <= vehicles.size()) {
      picked.push_back(static_cast<std::size_t>(o.vehicle) - 1);
    } else {
      fail("vehicle", std::to_string(o.vehicle),
           "a position in the train, 1 to " + std::to_string(vehicles.size()) +
               (unit_size < vehicles.size() ? " (units × vehicles per unit)" : ""));
    }
  } else if (o.unit_vehicle != 0) {
    if (static_cast<std::size_t>(o.unit_vehicle) <= unit_size) {
      for (std::size_t i = static_cast<std::size_t>(o.unit_vehicle) - 1; i < vehicles.size(); i += unit_size) {
        picked.push_back(i);
      }
    } else {
      fail("unit_vehicle", std::to_string(o.unit_vehicle), "a position in a unit, 1 to " + std::to_string(unit_size));
    }
  } else if (!o.vehicle_name.empty()) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
      if (vehicles[i].name == o.vehicle_name) picked.push_back(i);
      if (std::find(names.begin(), names.end(), vehicles[i].name) == names.end()) names.push_back(vehicles[i].name);
    }
    if (picked.empty())
      fail("vehicle_name", "\"" + o.vehicle_name + "\"", "the name of a vehicle: " + quoted_list(names));
  }
  return picked;
}

}  // namespace

std::span<const Choice<std::string>> preset_choices() {
  static const std::vector<Choice<std::string>> choices = [] {
    std::vector<Choice<std::string>> c;
    for (const EmbeddedFile& f : embedded_files()) {
      if (f.path.starts_with(preset_dir) && f.path.ends_with(".toml")) {
        const std::string_view name = f.path.substr(preset_dir.size(), f.path.size() - preset_dir.size() - 5);
        c.push_back({name, std::string(name), "built-in train"});
      }
    }
    return c;
  }();
  return choices;
}

Scenario expand(const ScenarioSpec& spec, std::vector<InputProblem>& problems, TrainSources* sources) {
  const TrainSpec& t = spec.train;
  Scenario sc = spec.scenario;

  // The preset, then the file's own train keys over it.
  sc.train = t.preset.empty() ? TrainParams{} : preset_train(t.preset, problems);
  if (const Node* vehicles = t.keys.find("vehicles"); vehicles && !t.preset.empty()) {
    InputProblem p = problem_at(vehicles, t.keys, "train.vehicles", "");
    p.problem = "train.vehicles and train.preset together (the preset's vehicles would be replaced)";
    p.expected =
        "either train.preset, with its vehicles changed by [[train.overrides]] (vehicle = N, unit_vehicle = N "
        "or vehicle_name = \"…\", then the keys to change), or [[train.vehicles]] without a preset";
    problems.push_back(std::move(p));
  }
  read_table(t.keys, "train", sc.train, problems);

  // Coupled units: the vehicles and the Davis resistance given are per unit.
  std::vector<VehicleParams>& vehicles = sc.train.vehicles;
  const std::size_t unit_size = vehicles.size();
  const std::vector<VehicleParams> unit = vehicles;
  for (int u = 1; u < t.units; ++u) vehicles.insert(vehicles.end(), unit.begin(), unit.end());
  const auto units = static_cast<double>(t.units);
  sc.train.davis = {units * sc.train.davis.A, units * sc.train.davis.B, units * sc.train.davis.C};

  std::vector<std::vector<const Node*>> overlays(vehicles.size());
  if (t.all_vehicles.is_table()) {
    std::vector<std::size_t> all(vehicles.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    apply_overlay(t.all_vehicles, "train.all_vehicles", all, vehicles, problems);
    for (auto& applied : overlays) applied.push_back(&t.all_vehicles);
  }
  for (std::size_t k = 0; k < t.overrides.size(); ++k) {
    const VehicleOverride& o = t.overrides[k];
    const std::string path = "train.overrides[" + std::to_string(k) + "]";
    const std::vector<std::size_t> picked = selected(o, path, unit_size, vehicles, problems);
    apply_overlay(o.keys, path, picked, vehicles, problems);
    for (const std::size_t i : picked) overlays[i].push_back(&o.keys);
  }
  if (sources) sources->overlays = std::move(overlays);
  return sc;
}

}  // namespace labrador::io
