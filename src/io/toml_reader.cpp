#include "io/toml_reader.hpp"

#include <charconv>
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
  const std::string unit = dim == Dimension::dimensionless || dim == Dimension::gradient ? "" : " " + std::string(si_unit(dim));
  const bool has_min = std::isfinite(b.min);
  const bool has_max = std::isfinite(b.max);
  s << "a value";
  if (has_min) s << (b.min_open ? " > " : " ≥ ") << b.min << unit;
  if (has_min && has_max) s << " and";
  if (has_max) s << (b.max_open ? " < " : " ≤ ") << b.max << unit;
  if (!b.reason.empty()) s << " (" << b.reason << ")";
  return s.str();
}

std::string node_text(const toml::node& n) {
  // A float in its shortest round-trip form ("0.3", not toml++'s
  // "0.29999999999999999"), so the value reads as the user wrote it.
  if (const toml::value<double>* f = n.as_floating_point(); f && std::isfinite(f->get())) {
    char buf[32];
    const auto end = std::to_chars(buf, buf + sizeof buf, f->get()).ptr;
    std::string text(buf, end);
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
  }
  std::ostringstream s;
  n.visit([&s](const auto& v) { s << v; });
  return s.str();
}

InputProblem problem_at(const toml::node* n, const toml::node& fallback, std::string key, std::string expected) {
  const toml::node& at = n ? *n : fallback;
  InputProblem p;
  const toml::source_region& src = at.source();
  p.file = src.path ? *src.path : std::string("<input>");
  p.line = static_cast<int>(src.begin.line);
  p.column = static_cast<int>(src.begin.column);
  p.key = std::move(key);
  if (n && !n->is_table() && !n->is_array_of_tables()) p.value = node_text(*n);
  p.expected = std::move(expected);
  return p;
}

const toml::node* TomlReader::take(std::string_view key) {
  known_.insert(std::string(key));
  return table_.get(key);
}

std::string TomlReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void TomlReader::report(const toml::node* n, std::string_view key, std::string expected) {
  problems_.push_back(problem_at(n, table_, key_path(key), std::move(expected)));
}

bool TomlReader::read_quantity(const toml::node& n, std::string_view key, Dimension dim, Bounds b, double& out) {
  double value = 0.0;
  if (n.is_integer()) {
    value = static_cast<double>(n.as_integer()->get());
  } else if (n.is_floating_point()) {
    value = n.as_floating_point()->get();
  } else if (n.is_string()) {
    try {
      value = parse_quantity(n.as_string()->get(), dim);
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

void TomlReader::quantity(double& x, const Field& f, Bounds b) {
  if (const toml::node* n = take(f.key)) read_quantity(*n, f.key, f.dim, b, x);
}

void TomlReader::optional_quantity(std::optional<double>& x, const Field& f, Bounds b) {
  if (const toml::node* n = take(f.key)) {
    double value = 0.0;
    if (read_quantity(*n, f.key, f.dim, b, value)) x = value;
  }
}

void TomlReader::integer(int& x, const Field& f, int min, int max) {
  const toml::node* n = take(f.key);
  if (!n) return;
  if (!n->is_integer() || n->as_integer()->get() < min || n->as_integer()->get() > max) {
    return report(n, f.key, "a whole number from " + std::to_string(min) + " to " + std::to_string(max));
  }
  x = static_cast<int>(n->as_integer()->get());
}

void TomlReader::flag(bool& x, const Field& f) {
  const toml::node* n = take(f.key);
  if (!n) return;
  if (!n->is_boolean()) return report(n, f.key, "true or false");
  x = n->as_boolean()->get();
}

void TomlReader::text(std::string& x, const Field& f) {
  const toml::node* n = take(f.key);
  if (!n) return;
  if (!n->is_string()) return report(n, f.key, "a string");
  x = n->as_string()->get();
}

void TomlReader::text_list(std::vector<std::string>& x, const Field& f) {
  const toml::node* n = take(f.key);
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a) return report(n, f.key, "an array of strings");
  std::vector<std::string> items;
  for (const toml::node& e : *a) {
    if (!e.is_string()) return report(&e, f.key, "an array of strings");
    items.push_back(e.as_string()->get());
  }
  x = std::move(items);
}

void TomlReader::quantity_list(std::vector<double>& x, const Field& f, Bounds b) {
  const toml::node* n = take(f.key);
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a) return report(n, f.key, "an array of " + describe_quantity(f.dim));
  std::vector<double> items;
  for (const toml::node& e : *a) {
    double value = 0.0;
    if (!read_quantity(e, f.key, f.dim, b, value)) return;
    items.push_back(value);
  }
  x = std::move(items);
}

void TomlReader::integer_list(std::vector<int>& x, const Field& f, int min, int max) {
  const toml::node* n = take(f.key);
  if (!n) return;
  const toml::array* a = n->as_array();
  const std::string expected = "an array of whole numbers from " + std::to_string(min) + " to " + std::to_string(max);
  if (!a) return report(n, f.key, expected);
  std::vector<int> items;
  for (const toml::node& e : *a) {
    if (!e.is_integer() || e.as_integer()->get() < min || e.as_integer()->get() > max) return report(&e, f.key, expected);
    items.push_back(static_cast<int>(e.as_integer()->get()));
  }
  x = std::move(items);
}

void TomlReader::check(bool ok, std::string_view key, std::string_view expected) {
  if (!ok) report(table_.get(key), key, std::string(expected));
}

void TomlReader::finish() {
  for (const auto& [key, node] : table_) {
    if (known_.count(key.str())) continue;
    std::string names;
    for (const std::string& k : known_) names += (names.empty() ? "" : ", ") + k;
    InputProblem p = problem_at(&node, table_, key_path(key.str()), "one of the keys known here: " + names);
    p.value.clear();
    p.problem = "unknown key";
    problems_.push_back(std::move(p));
  }
}

}  // namespace labrador::io
