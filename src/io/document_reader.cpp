#include "io/document_reader.hpp"

#include <cmath>
#include <sstream>

namespace labrador::io {

std::string describe_quantity(Dimension dim) {
  if (dim == Dimension::dimensionless) return "a number";
  std::string units;
  for (const std::string_view u : accepted_units(dim)) units += (units.empty() ? "" : ", ") + std::string(u);
  return "a " + std::string(dimension_name(dim)) + " (a number in " + std::string(si_unit(dim)) +
         ", or a string with a unit: " + units + ")";
}

std::string describe_bounds(const Bounds& b, Dimension dim) {
  std::ostringstream s;
  const std::string unit =
      dim == Dimension::dimensionless || dim == Dimension::gradient ? "" : " " + std::string(si_unit(dim));
  const bool has_min = std::isfinite(b.min);
  const bool has_max = std::isfinite(b.max);
  s << "a value";
  if (has_min) s << (b.min_open ? " > " : " ≥ ") << b.min << unit;
  if (has_min && has_max) s << " and";
  if (has_max) s << (b.max_open ? " < " : " ≤ ") << b.max << unit;
  if (!b.reason.empty()) s << " (" << b.reason << ")";
  return s.str();
}

std::string quoting_hint(const Node& n) {
  const std::string text = node_text(n);
  const char* what = n.kind == Node::Kind::boolean ? "a TOML boolean" : "a TOML number";
  std::string hint = std::string(what) + ", not the string \"" + text + "\": write it in double quotes";
  // A --set's value is TOML too: the shell's quotes must keep the double ones.
  constexpr std::string_view set = "--set ";
  const std::string& source = n.origin.file;
  if (source.starts_with(set) && source.find('=') != std::string::npos) {
    const std::string key = source.substr(set.size(), source.find('=') - set.size());
    hint += ", on the command line --set '" + key + "=\"" + text + "\"'";
  }
  return hint;
}

InputProblem problem_at(const Node* n, const Node& fallback, std::string key, std::string expected) {
  const Node& at = n ? *n : fallback;
  InputProblem p;
  p.file = at.origin.file.empty() ? std::string("<input>") : at.origin.file;
  p.line = at.origin.line;
  p.column = at.origin.column;
  p.key = std::move(key);
  const bool array_of_tables = n && n->is_array() && !n->items.empty() && n->items.front().is_table();
  if (n && !n->is_table() && !array_of_tables) p.value = node_text(*n);
  p.expected = std::move(expected);
  return p;
}

namespace {

// The node `path` names, or the deepest one above it (`complete` false).
const Node* walk(const Node& root, std::string_view path, bool& complete) {
  complete = false;
  const Node* node = &root;
  std::size_t pos = 0;
  while (pos < path.size()) {
    const std::size_t end = path.find_first_of(".[", pos);
    const std::string_view key = path.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    const Node* child = node->find(key);
    if (!child) return node;
    node = child;
    pos = end == std::string::npos ? path.size() : end;
    while (pos < path.size() && path[pos] == '[') {
      const std::size_t close = path.find(']', pos);
      const std::size_t index = std::stoul(std::string(path.substr(pos + 1, close - pos - 1)));
      if (!node->is_array() || index >= node->items.size()) return node;
      node = &node->items[index];
      pos = close + 1;
    }
    if (pos < path.size() && path[pos] == '.') ++pos;
  }
  complete = true;
  return node;
}

}  // namespace

const Node* locate(const Node& root, std::string_view path) {
  bool complete = false;
  return walk(root, path, complete);
}

const Node* find_path(const Node& root, std::string_view path) {
  bool complete = false;
  const Node* node = walk(root, path, complete);
  return complete ? node : nullptr;
}

const Node* DocumentReader::take(std::string_view key) {
  known_.insert(std::string(key));
  return table_.find(key);
}

std::string DocumentReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void DocumentReader::report(const Node* n, std::string_view key, std::string expected,
                            const std::optional<std::string>& suggestion) {
  InputProblem p = problem_at(n, table_, key_path(key), std::move(expected));
  if (suggestion) p.suggestion = "\"" + *suggestion + "\"";
  problems_.push_back(std::move(p));
}

bool DocumentReader::read_quantity(const Node& n, std::string_view key, Dimension dim, Bounds b, double& out) {
  double value = 0.0;
  if (n.kind == Node::Kind::integer) {
    value = static_cast<double>(n.integer);
  } else if (n.kind == Node::Kind::floating) {
    value = n.floating;
  } else if (n.kind == Node::Kind::string) {
    try {
      value = parse_quantity(n.string, dim);
    } catch (const UnitError& e) {
      report(&n, key, describe_quantity(dim) + "; " + e.what());
      return false;
    }
  } else {
    report(&n, key, describe_quantity(dim));
    return false;
  }
  if (std::isnan(value)) {
    report(&n, key, "a number, not nan");
    return false;
  }
  if (!b.contains(value)) {
    report(&n, key, describe_bounds(b, dim));
    return false;
  }
  out = value;
  return true;
}

void DocumentReader::quantity(double& x, const Field& f, Bounds b) {
  if (const Node* n = take(f.key)) read_quantity(*n, f.key, f.dim, b, x);
}

void DocumentReader::optional_quantity(std::optional<double>& x, const Field& f, Bounds b) {
  if (const Node* n = take(f.key)) {
    double value = 0.0;
    if (read_quantity(*n, f.key, f.dim, b, value)) x = value;
  }
}

void DocumentReader::integer(int& x, const Field& f, int min, int max) {
  const Node* n = take(f.key);
  if (!n) return;
  if (n->kind != Node::Kind::integer || n->integer < min || n->integer > max) {
    return report(n, f.key, "a whole number from " + std::to_string(min) + " to " + std::to_string(max));
  }
  x = static_cast<int>(n->integer);
}

void DocumentReader::flag(bool& x, const Field& f) {
  const Node* n = take(f.key);
  if (!n) return;
  if (n->kind != Node::Kind::boolean) return report(n, f.key, "true or false");
  x = n->boolean;
}

void DocumentReader::text(std::string& x, const Field& f) {
  const Node* n = take(f.key);
  if (!n) return;
  if (n->kind != Node::Kind::string) {
    report(n, f.key, "a string");
    if (n->kind == Node::Kind::boolean || n->kind == Node::Kind::integer || n->kind == Node::Kind::floating) {
      problems_.back().problem = quoting_hint(*n);
    }
    return;
  }
  x = n->string;
}

void DocumentReader::text_list(std::vector<std::string>& x, const Field& f) {
  const Node* n = take(f.key);
  if (!n) return;
  if (!n->is_array()) return report(n, f.key, "an array of strings");
  std::vector<std::string> items;
  for (const Node& e : n->items) {
    if (e.kind != Node::Kind::string) return report(&e, f.key, "an array of strings");
    items.push_back(e.string);
  }
  x = std::move(items);
}

void DocumentReader::quantity_list(std::vector<double>& x, const Field& f, Bounds b) {
  const Node* n = take(f.key);
  if (!n) return;
  if (!n->is_array()) return report(n, f.key, "an array of " + describe_quantity(f.dim));
  std::vector<double> items;
  for (const Node& e : n->items) {
    double value = 0.0;
    if (!read_quantity(e, f.key, f.dim, b, value)) return;
    items.push_back(value);
  }
  x = std::move(items);
}

void DocumentReader::integer_list(std::vector<int>& x, const Field& f, int min, int max) {
  const Node* n = take(f.key);
  if (!n) return;
  const std::string expected = "an array of whole numbers from " + std::to_string(min) + " to " + std::to_string(max);
  if (!n->is_array()) return report(n, f.key, expected);
  std::vector<int> items;
  for (const Node& e : n->items) {
    if (e.kind != Node::Kind::integer || e.integer < min || e.integer > max) return report(&e, f.key, expected);
    items.push_back(static_cast<int>(e.integer));
  }
  x = std::move(items);
}

void DocumentReader::check(bool ok, std::string_view key, std::string_view expected) {
  if (!ok) report(table_.find(key), key, std::string(expected));
}

void DocumentReader::finish() {
  for (const auto& [key, node] : table_.members) {
    if (known_.count(key)) continue;
    std::string names;
    for (const std::string& k : known_) names += (names.empty() ? "" : ", ") + k;
    InputProblem p = problem_at(&node, table_, key_path(key), "one of the keys known here: " + names);
    p.value.clear();
    p.problem = "unknown key";
    if (const auto near = closest_name(key, known_)) p.suggestion = "'" + *near + "'";
    problems_.push_back(std::move(p));
  }
}

}  // namespace labrador::io
