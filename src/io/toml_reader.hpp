// io/toml_reader.hpp — strict reading of a parameter struct from a TOML table.
//
// A visitor of the field list (core/fields.hpp). Every key read is checked
// for type, unit and bounds; keys that no field names are errors (a misspelt
// key never silently falls back to a default). Problems are collected, each
// with file:line:column, key path, value and what was expected, so that one
// run of `labrador check` reports them all.
#pragma once

#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/fields.hpp"
#include "io/input_error.hpp"

namespace labrador::io {

// "a speed (a number in m/s, or a string with a unit: m/s, km/h, mph, kn)".
std::string describe_quantity(Dimension dim);
// "a value > 0 m/s".
std::string describe_bounds(const Bounds& b, Dimension dim);
// The value of a node as it would be written in TOML.
std::string node_text(const toml::node& n);
// Problem located at node n (or at `fallback` when n is null).
InputProblem problem_at(const toml::node* n, const toml::node& fallback, std::string key, std::string expected);

class TomlReader {
 public:
  TomlReader(const toml::table& table, std::string path, std::vector<InputProblem>& problems)
      : table_(table), path_(std::move(path)), problems_(problems) {}

  void quantity(double& x, const Field& f, Bounds b);
  void optional_quantity(std::optional<double>& x, const Field& f, Bounds b);
  void integer(int& x, const Field& f, int min, int max);
  void flag(bool& x, const Field& f);
  void text(std::string& x, const Field& f);
  void text_list(std::vector<std::string>& x, const Field& f);
  void quantity_list(std::vector<double>& x, const Field& f, Bounds b);
  void integer_list(std::vector<int>& x, const Field& f, int min, int max);
  void check(bool ok, std::string_view key, std::string_view expected);

  template <class E>
  void choice(E& x, const Field& f, std::span<const Choice<E>> choices) {
    const toml::node* n = take(f.key);
    if (!n) return;
    std::string names;
    for (const Choice<E>& c : choices) {
      if (n->is_string() && n->as_string()->get() == c.name) {
        x = c.value;
        return;
      }
      names += (names.empty() ? "\"" : ", \"") + std::string(c.name) + "\"";
    }
    report(n, f.key, "one of " + names);
  }

  template <class T>
  void table(T& x, const Field& f) {
    const toml::node* n = take(f.key);
    if (!n) return;
    if (!n->is_table()) return report(n, f.key, "a table");
    TomlReader sub(*n->as_table(), key_path(f.key), problems_);
    visit(sub, x);
    sub.finish();
  }

  template <class T>
  void table_list(std::vector<T>& x, const Field& f) {
    const toml::node* n = take(f.key);
    if (!n) return;
    if (!n->is_array()) return report(n, f.key, "an array of tables ([[" + key_path(f.key) + "]])");
    std::vector<T> items;
    const toml::array& a = *n->as_array();
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string item_path = key_path(f.key) + "[" + std::to_string(i) + "]";
      if (!a[i].is_table()) {
        problems_.push_back(problem_at(&a[i], table_, item_path, "a table"));
        continue;
      }
      T item{};
      TomlReader sub(*a[i].as_table(), item_path, problems_);
      visit(sub, item);
      sub.finish();
      items.push_back(std::move(item));
    }
    x = std::move(items);
  }

  // Reports every key of the table that no field named.
  void finish();

 private:
  const toml::node* take(std::string_view key);
  void report(const toml::node* n, std::string_view key, std::string expected);
  [[nodiscard]] std::string key_path(std::string_view key) const;
  bool read_quantity(const toml::node& n, std::string_view key, Dimension dim, Bounds b, double& out);

  const toml::table& table_;
  std::string path_;
  std::vector<InputProblem>& problems_;
  std::set<std::string, std::less<>> known_;
};

}  // namespace labrador::io
