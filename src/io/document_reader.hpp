// io/document_reader.hpp — strict reading of a parameter struct from a document.
//
// The one reader of the field list (core/fields.hpp), for every syntax: it
// reads a table of the document tree (io/document.hpp) that the TOML or JSON
// parser built. Every key read is checked for type, unit and bounds; keys that
// no field names are errors (a misspelt key never silently falls back to a
// default). Problems are collected, each with where it came from
// (file:line:column, or the file alone for JSON), key path, value and what was
// expected, so that one run of `labrador check` reports them all. Unknown keys
// and names are reported with the known one closest to them ("did you mean",
// core/suggest.hpp) and every one known at that place.
//
// Besides the core field kinds it reads two kinds the scenario spec uses
// (io/scenario_spec.hpp): an overlay — a partial table of T's keys, kept as a
// document and read later over an already filled T — given as a sub-table
// (`overlay<T>`) or as the keys of this table that T names (`overlay_here<T>`).
#pragma once

#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/fields.hpp"
#include "core/suggest.hpp"
#include "io/document.hpp"
#include "io/input_error.hpp"

namespace labrador::io {

// "a speed (a number in m/s, or a string with a unit: m/s, km/h, mph, kn)".
std::string describe_quantity(Dimension dim);
// "a value > 0 m/s".
std::string describe_bounds(const Bounds& b, Dimension dim);
// The node a dotted path names ("environment.adhesion[2].from"), or the
// deepest existing node above it, so that a problem found after reading
// (compile, warnings) points at a line.
const Node* locate(const Node& root, std::string_view path);
// The node a dotted path names, or null when the document has none.
const Node* find_path(const Node& root, std::string_view path);
// For a value a string field wanted but TOML read as a boolean or number
// (reference = true): how to write it as the string, on the command line too.
std::string quoting_hint(const Node& n);
// Problem located at node n (or at `fallback` when n is null).
InputProblem problem_at(const Node* n, const Node& fallback, std::string key, std::string expected);

// The keys a struct's field list names at its top level.
class KeyNames {
 public:
  std::set<std::string, std::less<>> keys;

  void quantity(double&, const Field& f, Bounds) { add(f); }
  void optional_quantity(std::optional<double>&, const Field& f, Bounds) { add(f); }
  void integer(int&, const Field& f, int, int) { add(f); }
  void flag(bool&, const Field& f) { add(f); }
  void text(std::string&, const Field& f) { add(f); }
  void text_list(std::vector<std::string>&, const Field& f) { add(f); }
  void quantity_list(std::vector<double>&, const Field& f, Bounds) { add(f); }
  void integer_list(std::vector<int>&, const Field& f, int, int) { add(f); }
  void check(bool, std::string_view, std::string_view) {}
  template <class E>
  void choice(E&, const Field& f, std::span<const Choice<E>>) {
    add(f);
  }
  template <class T>
  void table(T&, const Field& f) {
    add(f);
  }
  template <class T>
  void table_list(std::vector<T>&, const Field& f) {
    add(f);
  }

 private:
  void add(const Field& f) { keys.emplace(f.key); }
};

class DocumentReader {
 public:
  // `table` must be a table node; `path` is its key path ("" at the root).
  DocumentReader(const Node& table, std::string path, std::vector<InputProblem>& problems)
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
    const Node* n = take(f.key);
    if (!n) return;
    std::string names;
    ClosestName closest(n->kind == Node::Kind::string ? n->string : "");
    bool unquoted = false;  // `true` or `1` where the choice is the string "true" or "1"
    for (const Choice<E>& c : choices) {
      if (n->kind == Node::Kind::string && n->string == c.name) {
        x = c.value;
        return;
      }
      unquoted = unquoted || (n->kind != Node::Kind::string && node_text(*n) == c.name);
      names += (names.empty() ? "\"" : ", \"") + std::string(c.name) + "\"";
      closest.consider(c.name);
    }
    report(n, f.key, "one of " + names, closest.best());
    if (unquoted) problems_.back().problem = quoting_hint(*n);
  }

  template <class T>
  void table(T& x, const Field& f) {
    const Node* n = take(f.key);
    if (!n) return;
    if (!n->is_table()) return report(n, f.key, "a table");
    DocumentReader sub(*n, key_path(f.key), problems_);
    visit(sub, x);
    sub.finish();
  }

  template <class T>
  void table_list(std::vector<T>& x, const Field& f) {
    const Node* n = take(f.key);
    if (!n) return;
    if (!n->is_array()) return report(n, f.key, "an array of tables ([[" + key_path(f.key) + "]])");
    std::vector<T> items;
    for (std::size_t i = 0; i < n->items.size(); ++i) {
      const Node& e = n->items[i];
      const std::string item_path = key_path(f.key) + "[" + std::to_string(i) + "]";
      if (!e.is_table()) {
        problems_.push_back(problem_at(&e, table_, item_path, "a table"));
        continue;
      }
      T item{};
      DocumentReader sub(e, item_path, problems_);
      visit(sub, item);
      sub.finish();
      items.push_back(std::move(item));
    }
    x = std::move(items);
  }

  // A sub-table of T's keys, kept unread (its keys are checked when it is
  // read over a T). Absent: x stays null.
  template <class T>
  void overlay(Node& x, const Field& f) {
    const Node* n = take(f.key);
    if (!n) return;
    if (!n->is_table()) return report(n, f.key, "a table (" + std::string(f.meaning) + ")");
    x = *n;
  }

  // The keys of this table that T's field list names, as a table kept
  // unread; the table's other keys remain for the other fields (or finish()).
  template <class T>
  void overlay_here(Node& x, const Field&) {
    KeyNames names;
    T t{};
    visit(names, t);
    x = table_node(table_.origin);
    known_.insert(names.keys.begin(), names.keys.end());
    for (const auto& [key, value] : table_.members) {
      if (names.keys.count(key)) x.members.emplace_back(key, value);
    }
  }

  // Reports every key of the table that no field named.
  void finish();

 private:
  const Node* take(std::string_view key);
  void report(const Node* n, std::string_view key, std::string expected,
              const std::optional<std::string>& suggestion = std::nullopt);
  [[nodiscard]] std::string key_path(std::string_view key) const;
  bool read_quantity(const Node& n, std::string_view key, Dimension dim, Bounds b, double& out);

  const Node& table_;
  std::string path_;
  std::vector<InputProblem>& problems_;
  std::set<std::string, std::less<>> known_;
};

// Reads `x` from the table `table` (path: its key path), collecting problems.
template <class T>
void read_table(const Node& table, const std::string& path, T& x, std::vector<InputProblem>& problems) {
  DocumentReader reader(table, path, problems);
  visit(reader, x);
  reader.finish();
}

}  // namespace labrador::io
