#include "io/scenario_loader.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "io/document_reader.hpp"
#include "io/document_writer.hpp"
#include "io/embedded_files.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "io/json_document.hpp"
#include "io/scenario_spec.hpp"
#include "io/scenario_warnings.hpp"
#include "io/toml_document.hpp"
#include "simulation/heap_bytes.hpp"

namespace labrador::io {
namespace {

constexpr std::string_view default_scenario_file = "default.toml";
const std::string default_scenario_source = "scenarios/default.toml (built in)";

// A scenario says what train it is: an empty file, a bare [train] or a JSON
// {} would otherwise run a default car nobody asked for (issue 8).
void require_train(const Node& root, std::vector<InputProblem>& problems) {
  constexpr std::string_view what =
      "train.preset = \"class158-tare\" (or another preset of labrador list), or the "
      "train car by car as [[train.vehicles]] tables";
  if (!root.is_table()) {
    InputProblem p = problem_at(&root, root, "",
                                "a table of scenario keys (in JSON an object, {\"train\": {\"preset\": "
                                "\"class158-tare\"}, …}) with " +
                                    std::string(what));
    p.value.clear();
    p.problem = "the document is not a table";
    problems.push_back(std::move(p));
    return;
  }
  const Node* train = root.find("train");
  if (train && train->is_table() && (train->find("preset") || train->find("vehicles"))) return;
  if (train && !train->is_table()) return;  // the reader reports it
  InputProblem p = problem_at(train, root, "train", std::string(what));
  p.value.clear();
  p.problem = "the scenario does not say what train it is";
  problems.push_back(std::move(p));
}

// Whether reading left no train to set up (no preset, a preset or units
// that could not be read): compile() would only report that again.
bool train_unknown(const std::vector<InputProblem>& problems) {
  return std::any_of(problems.begin(), problems.end(), [](const InputProblem& p) {
    return p.key == "train" || p.key == "train.preset" || p.key == "train.units" || p.key == "train.vehicles";
  });
}

// What a key is about, to tell a problem compile() finds from one that
// follows from a value reading refused (left at its default, or kept though
// a cross-field rule failed): a vehicle's key wherever it was written
// (train.vehicles[i], all_vehicles, overrides), indices dropped, its first
// two parts ("environment.adhesion", "vehicle.sander"); the keys that place
// the wheelsets, which the map resolution is checked against, are one.
std::string subject(std::string_view key) {
  for (const std::string_view geometry :
       {"wheelset_spacing", "bogie_spacing", "wheelset_positions", "environment.conditioning"}) {
    if (key.ends_with(geometry) || key.find(std::string(geometry) + ".") != std::string_view::npos) {
      return "wheelset geometry";
    }
  }
  for (const std::string_view vehicle : {"train.vehicles[", "train.overrides[", "train.all_vehicles."}) {
    if (!key.starts_with(vehicle)) continue;
    const std::size_t dot = key.find('.', vehicle.size() - 1);
    key = dot == std::string_view::npos ? std::string_view{} : key.substr(dot + 1);
    std::string s = "vehicle";
    if (!key.empty()) s += "." + std::string(key);
    return subject(s);
  }
  std::string s;
  int parts = 0;
  for (std::size_t i = 0; i < key.size() && parts < 2; ++i) {
    if (key[i] == '[') {
      i = std::min(key.find(']', i), key.size());
    } else if (key[i] == '.') {
      if (++parts < 2) s.push_back('.');
    } else {
      s.push_back(key[i]);
    }
  }
  return s;
}

// The node of the document a problem compile() found at `path` points at. A
// vehicle's key (train.vehicles[i]. …) is where it was last written: the last
// override that selected the vehicle and sets it, else all_vehicles, else the
// file's own train.vehicles (one unit's), else the preset it came from.
const Node* locate_compiled(const Node& root, const ScenarioSpec& spec, const TrainSources& sources,
                            const std::string& path) {
  constexpr std::string_view vehicles = "train.vehicles[";
  const std::size_t close = path.find(']');
  if (!path.starts_with(vehicles) || close == std::string::npos || close + 1 >= path.size()) return locate(root, path);
  const std::size_t i = std::stoul(path.substr(vehicles.size(), close - vehicles.size()));
  const std::string rest = path.substr(close + 2);
  if (i < sources.overlays.size()) {
    for (auto it = sources.overlays[i].rbegin(); it != sources.overlays[i].rend(); ++it) {
      if (const Node* n = find_path(**it, rest)) return n;
    }
  }
  const Node* own = spec.train.keys.find("vehicles");
  if (own && own->is_array() && !own->items.empty()) {
    if (const Node* n = find_path(own->items[i % own->items.size()], rest)) return n;
  }
  if (const Node* preset = find_path(root, "train.preset")) return preset;
  return locate(root, path);
}

// wsp.plugin is relative to the scenario file (docs/wsp.md "Plug-in
// controllers"); a scenario not read from a file takes it from the working
// directory.
void resolve_plugin_paths(Scenario& sc, const std::string& source) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(source, ec)) return;
  const fs::path dir = fs::absolute(source, ec).parent_path();
  for (VehicleParams& v : sc.train.vehicles) {
    if (!v.wsp.plugin.empty() && fs::path(v.wsp.plugin).is_relative()) {
      v.wsp.plugin = (dir / v.wsp.plugin).lexically_normal().string();
    }
  }
}

LoadedScenario load(const Node& root, const std::string& source) {
  std::vector<InputProblem> problems;
  if (!root.is_table()) {
    require_train(root, problems);
    throw InputError(std::move(problems));
  }
  ScenarioSpec spec;
  read_table(root, "", spec, problems);
  TrainSources sources;
  Scenario sc = expand(spec, problems, &sources);
  resolve_plugin_paths(sc, source);
  require_train(root, problems);
  // A file with very many problems (a hostile one) is reported without compiling it.
  constexpr std::size_t max_problems_before_compile = 50;
  if (train_unknown(problems) || problems.size() >= max_problems_before_compile) throw InputError(std::move(problems));

  // Compiled even when reading found problems, for those only compile finds
  // (segments, names, resource limits), all in one report; but not one that
  // follows from a value already reported.
  const std::size_t read = problems.size();
  try {
    Model model = compile(sc);
    if (!problems.empty()) throw InputError(std::move(problems));
    std::vector<InputProblem> warnings = scenario_warnings(root, sc);
    return {source, std::move(sc), std::move(model), std::move(warnings)};
  } catch (const ScenarioError& e) {
    std::vector<std::pair<const Node*, std::string>> reported;  // one line for a value all vehicles share
    for (const ScenarioProblem& found : e.problems()) {
      const bool follows = std::any_of(problems.begin(), problems.begin() + static_cast<std::ptrdiff_t>(read),
                                       [&](const InputProblem& p) { return subject(p.key) == subject(found.path); });
      if (follows) continue;
      const Node* n = locate_compiled(root, spec, sources, found.path);
      if (std::find(reported.begin(), reported.end(), std::pair{n, found.message}) != reported.end()) continue;
      reported.emplace_back(n, found.message);
      InputProblem p = problem_at(n, root, found.path, found.message);
      p.suggestion = found.suggestion;
      if (n == &root || n->is_table() || n->is_array()) p.value.clear();
      problems.push_back(std::move(p));
    }
    throw InputError(std::move(problems));
  }
}

// The scenario with the built-in adhesion conditions its segments name
// listed as its own, so the echo records their values too.
Scenario self_contained(Scenario sc) {
  for (const AdhesionSegmentParams& seg : sc.environment.adhesion) {
    const auto listed = [&seg](const NamedConditionParams& c) { return c.name == seg.condition; };
    if (std::any_of(sc.adhesion_conditions.begin(), sc.adhesion_conditions.end(), listed)) continue;
    if (const auto builtin = find_builtin_adhesion_condition(seg.condition)) {
      sc.adhesion_conditions.push_back({seg.condition, *builtin});
    }
  }
  return sc;
}

Node resolved_document(const Scenario& scenario) {
  Node root = table_node({});
  DocumentWriter writer(root);
  Scenario copy = self_contained(scenario);
  visit(writer, copy);
  return root;
}

}  // namespace

LoadedScenario load_scenario_text(std::string_view toml, const std::string& source_name,
                                  const std::vector<Assignment>& edits) {
  Node root = parse_toml_document(toml, source_name);
  assign_all(root, edits);
  return load(root, source_name);
}

LoadedScenario load_scenario_json(std::string_view json, const std::string& source_name) {
  return load(parse_json_document(json, source_name), source_name);
}

Node read_scenario_document(const std::filesystem::path& path) {
  const std::string text = read_scenario_file_text(path);
  if (path.extension() == ".json") return parse_json_document(text, path.string());
  return parse_toml_document(text, path.string());
}

LoadedScenario load_scenario_file(const std::filesystem::path& path, const std::vector<Assignment>& edits) {
  Node root = read_scenario_document(path);
  assign_all(root, edits);
  return load(root, path.string());
}

Node default_scenario_document() {
  return parse_toml_document(*find_embedded_file(default_scenario_file), default_scenario_source);
}

LoadedScenario load_default_scenario(const std::vector<Assignment>& edits) {
  Node root = default_scenario_document();
  assign_all(root, edits);
  return load(root, std::string(default_scenario_source));
}

LoadedScenario load_scenario_document(const Node& root, const std::string& source) { return load(root, source); }

std::size_t heap_bytes(const LoadedScenario& loaded) noexcept {
  return labrador::heap_bytes(loaded.source) + labrador::heap_bytes(loaded.scenario) +
         labrador::heap_bytes(loaded.model) + labrador::heap_bytes(loaded.warnings);
}

std::vector<WarningSummary> warning_summaries(const LoadedScenario& loaded) {
  std::vector<WarningSummary> out;
  for (const InputProblem& w : loaded.warnings) out.push_back({w.key, w.message()});
  return out;
}

std::string resolved_scenario_toml(const Scenario& scenario, const std::string& source) {
  std::ostringstream out;
  out << "# Resolved scenario written by labrador: every parameter, presets expanded,\n"
      << "# all values in SI units (m, kg, s, N, Pa, rad/s; gradients and ratios as fractions).\n"
      << "# Source: " << source << "\n"
      << "# `labrador run` on this file reproduces the run bit for bit.\n\n"
      << toml_text(resolved_document(scenario)) << "\n";
  return out.str();
}

std::string resolved_scenario_json(const Scenario& scenario) { return json_text(resolved_document(scenario)); }

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const Choice<std::string>& c : preset_choices()) names.push_back(c.value);
  return names;
}

}  // namespace labrador::io
