#include "io/scenario_loader.hpp"

#include <algorithm>
#include <sstream>

#include "io/document_reader.hpp"
#include "io/document_writer.hpp"
#include "io/embedded_files.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "io/json_document.hpp"
#include "io/scenario_spec.hpp"
#include "io/toml_document.hpp"

namespace labrador::io {
namespace {

constexpr std::string_view default_scenario_file = "default.toml";
const std::string default_scenario_source = "scenarios/default.toml (built in)";

// The node a dotted path names ("environment.adhesion[2].from"), or the
// deepest existing node above it, so a semantic error points at a line.
const Node* locate(const Node& root, const std::string& path) {
  const Node* node = &root;
  std::size_t pos = 0;
  while (pos < path.size()) {
    const std::size_t end = path.find_first_of(".[", pos);
    const std::string key = path.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    const Node* child = node->find(key);
    if (!child) return node;
    node = child;
    pos = end == std::string::npos ? path.size() : end;
    while (pos < path.size() && path[pos] == '[') {
      const std::size_t close = path.find(']', pos);
      const std::size_t index = std::stoul(path.substr(pos + 1, close - pos - 1));
      if (!node->is_array() || index >= node->items.size()) return node;
      node = &node->items[index];
      pos = close + 1;
    }
    if (pos < path.size() && path[pos] == '.') ++pos;
  }
  return node;
}

LoadedScenario load(const Node& root, const std::string& source) {
  std::vector<InputProblem> problems;
  ScenarioSpec spec;
  read_table(root, "", spec, problems);
  Scenario sc = expand(spec, problems);
  if (!problems.empty()) throw InputError(std::move(problems));

  try {
    Model model = compile(sc);
    return {source, std::move(sc), std::move(model)};
  } catch (const ScenarioError& e) {
    const Node* n = locate(root, e.path());
    InputProblem p = problem_at(n, root, e.path(), e.what());
    if (n == &root || n->is_table() || n->is_array()) p.value.clear();
    throw InputError({p});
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
