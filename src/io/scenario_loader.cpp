#include "io/scenario_loader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "io/embedded_files.hpp"
#include "io/file_text.hpp"
#include "io/input_error.hpp"
#include "io/toml_reader.hpp"
#include "io/toml_writer.hpp"

namespace labrador::io {
namespace {

constexpr std::string_view preset_dir = "presets/";
constexpr std::string_view default_scenario_file = "default.toml";

toml::table parse_toml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    InputProblem p;
    p.file = source;
    p.line = static_cast<int>(e.source().begin.line);
    p.column = static_cast<int>(e.source().begin.column);
    p.problem = "TOML syntax error: " + std::string(e.description());
    p.expected = "a valid TOML document";
    throw InputError({p});
  }
}

// The node a dotted path names ("environment.adhesion[2].from"), or the
// deepest existing node above it, so a semantic error points at a line.
const toml::node* locate(const toml::table& root, const std::string& path) {
  const toml::node* node = &root;
  std::size_t pos = 0;
  while (pos < path.size()) {
    const std::size_t end = path.find_first_of(".[", pos);
    const std::string key = path.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    const toml::table* t = node->as_table();
    const toml::node* child = t ? t->get(key) : nullptr;
    if (!child) return node;
    node = child;
    pos = end == std::string::npos ? path.size() : end;
    while (pos < path.size() && path[pos] == '[') {
      const std::size_t close = path.find(']', pos);
      const std::size_t index = std::stoul(path.substr(pos + 1, close - pos - 1));
      const toml::array* a = node->as_array();
      if (!a || index >= a->size()) return node;
      node = a->get(index);
      pos = close + 1;
    }
    if (pos < path.size() && path[pos] == '.') ++pos;
  }
  return node;
}

// Takes `key` out of `table` (keeping its source position for errors).
std::optional<toml::table> take_table(toml::table& table, std::string_view key, const std::string& path,
                                      std::vector<InputProblem>& problems) {
  auto it = table.find(key);
  if (it == table.end()) return std::nullopt;
  if (!it->second.is_table()) {
    problems.push_back(problem_at(&it->second, table, path, "a table of vehicle keys"));
    table.erase(it);
    return std::nullopt;
  }
  toml::table t = std::move(*it->second.as_table());
  table.erase(it);
  return t;
}

LoadedScenario load(toml::table root, const std::string& source) {
  std::vector<InputProblem> problems;
  Scenario sc;
  std::optional<toml::table> all_vehicles;
  std::int64_t units = 1;

  if (toml::table* train = root["train"].as_table()) {
    if (const toml::node* preset = train->get("preset")) {
      const std::string name = preset->is_string() ? preset->as_string()->get() : std::string();
      const auto text = find_embedded_file(std::string(preset_dir) + name + ".toml");
      if (!text) {
        std::string names;
        for (const std::string& n : preset_names()) names += (names.empty() ? "" : ", ") + n;
        problems.push_back(problem_at(preset, *train, "train.preset", "the name of a built-in train: " + names));
      } else {
        const toml::table preset_root = parse_toml(*text, "scenarios/presets/" + name + ".toml (built in)");
        if (const toml::table* preset_train = preset_root["train"].as_table()) {
          TomlReader reader(*preset_train, "train", problems);
          visit(reader, sc.train);
          reader.finish();
        }
      }
      train->erase("preset");
    }
    if (const toml::node* n = train->get("units")) {
      if (!n->is_integer() || n->as_integer()->get() < 1 || n->as_integer()->get() > 100) {
        problems.push_back(problem_at(n, *train, "train.units", "a whole number of coupled units from 1 to 100"));
      } else {
        units = n->as_integer()->get();
      }
      train->erase("units");
    }
    all_vehicles = take_table(*train, "all_vehicles", "train.all_vehicles", problems);
  }

  TomlReader reader(root, "", problems);
  visit(reader, sc);
  reader.finish();

  if (all_vehicles) {
    // Report problems of the overlay once, not once per vehicle; a problem
    // that only some vehicle after the first has (a cross-field check with
    // that vehicle's own values) is still reported, naming the vehicle.
    std::vector<InputProblem> first;
    for (std::size_t i = 0; i < sc.train.vehicles.size(); ++i) {
      std::vector<InputProblem> found;
      TomlReader overlay(*all_vehicles, "train.all_vehicles", found);
      visit(overlay, sc.train.vehicles[i]);
      overlay.finish();
      for (InputProblem& p : found) {
        const auto same = [&p](const InputProblem& q) { return q.message() == p.message(); };
        if (std::any_of(first.begin(), first.end(), same)) continue;
        if (i > 0) p.problem = "applied to train.vehicles[" + std::to_string(i) + "]";
        if (i == 0) first.push_back(p);
        problems.push_back(std::move(p));
      }
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));

  // Coupled units: the vehicles and the Davis resistance given are per unit.
  const std::vector<VehicleParams> unit = sc.train.vehicles;
  for (std::int64_t u = 1; u < units; ++u) sc.train.vehicles.insert(sc.train.vehicles.end(), unit.begin(), unit.end());
  const auto unit_count = static_cast<double>(units);
  sc.train.davis = {unit_count * sc.train.davis.A, unit_count * sc.train.davis.B, unit_count * sc.train.davis.C};

  try {
    Model model = compile(sc);
    return {source, std::move(sc), std::move(model)};
  } catch (const ScenarioError& e) {
    const toml::node* n = locate(root, e.path());
    InputProblem p = problem_at(n, root, e.path(), e.what());
    if (n == &root || (n && (n->is_table() || n->is_array()))) p.value.clear();
    throw InputError({p});
  }
}

}  // namespace

LoadedScenario load_scenario_text(std::string_view text, const std::string& source_name) {
  return load(parse_toml(text, source_name), source_name);
}

LoadedScenario load_scenario_file(const std::filesystem::path& path) {
  return load_scenario_text(read_scenario_file_text(path), path.string());
}

LoadedScenario load_default_scenario() {
  const auto text = find_embedded_file(default_scenario_file);
  return load_scenario_text(*text, "scenarios/default.toml (built in)");
}

namespace {

// toml++ (as Debian builds it) writes every float with 17 significant
// digits (0.050000000000000003). Rewrites each float literal outside strings
// as the shortest text that reads back to the same double (0.05).
std::string shortest_floats(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  char quote = 0;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (quote != 0 || c == '\'' || c == '"') {
      if (quote == 0) {
        quote = c;
      } else if (c == quote) {
        quote = 0;
      } else if (c == '\\' && quote == '"' && i + 1 < text.size()) {
        out += text[i++];
      }
      out += text[i++];
      continue;
    }
    const bool starts_number = (std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '-') &&
                               (i == 0 || std::strchr(" =[,{\n", text[i - 1]) != nullptr);
    if (!starts_number) {
      out += text[i++];
      continue;
    }
    std::size_t end = i + 1;
    while (end < text.size() && std::strchr("0123456789.eE+-", text[end]) != nullptr) ++end;
    const std::string token = text.substr(i, end - i);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec == std::errc() && ptr == token.data() + token.size() && token.find_first_of(".eE") != std::string::npos) {
      std::string shortest = fmt::format("{}", value);
      if (shortest.find_first_of(".eE") == std::string::npos) shortest += ".0";
      out += shortest;
    } else {
      out += token;
    }
    i = end;
  }
  return out;
}

}  // namespace

std::string resolved_scenario_toml(const Scenario& scenario, const std::string& source) {
  toml::table root;
  TomlWriter writer(root);
  Scenario copy = scenario;
  visit(writer, copy);
  std::ostringstream table;
  table << root;
  std::ostringstream out;
  out << "# Resolved scenario written by labrador: every parameter, presets expanded,\n"
      << "# all values in SI units (m, kg, s, N, Pa, rad/s; gradients and ratios as fractions).\n"
      << "# Source: " << source << "\n"
      << "# `labrador run` on this file reproduces the run bit for bit.\n\n"
      << shortest_floats(table.str()) << "\n";
  return out.str();
}

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const EmbeddedFile& f : embedded_files()) {
    if (f.path.starts_with(preset_dir) && f.path.ends_with(".toml")) {
      names.emplace_back(f.path.substr(preset_dir.size(), f.path.size() - preset_dir.size() - 5));
    }
  }
  return names;
}

}  // namespace labrador::io
