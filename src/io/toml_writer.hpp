// io/toml_writer.hpp — the resolved scenario as TOML, every value in SI.
//
// A visitor of the field list that writes each field (defaults included, so
// the echo records exactly what ran). Reading the echo back gives the same
// Scenario, and so a bit-identical run.
#pragma once

#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "core/fields.hpp"

namespace labrador::io {

class TomlWriter {
 public:
  explicit TomlWriter(toml::table& table) : table_(table) {}

  // A non-finite value is never read (no bound admits one): it can only be a
  // field's default meaning "none" (an open track end, no sanding speed
  // limit), so it is left out and reading the echo back restores it.
  void quantity(double& x, const Field& f, Bounds) {
    if (std::isfinite(x)) table_.insert_or_assign(f.key, x);
  }
  void optional_quantity(std::optional<double>& x, const Field& f, Bounds) {
    if (x) table_.insert_or_assign(f.key, *x);
  }
  void integer(int& x, const Field& f, int, int) { table_.insert_or_assign(f.key, static_cast<int64_t>(x)); }
  void flag(bool& x, const Field& f) { table_.insert_or_assign(f.key, x); }
  void text(std::string& x, const Field& f) { table_.insert_or_assign(f.key, x); }
  void text_list(std::vector<std::string>& x, const Field& f) {
    toml::array a;
    for (const std::string& s : x) a.push_back(s);
    table_.insert_or_assign(f.key, std::move(a));
  }
  void quantity_list(std::vector<double>& x, const Field& f, Bounds) {
    toml::array a;
    for (const double v : x) a.push_back(v);
    table_.insert_or_assign(f.key, std::move(a));
  }
  void integer_list(std::vector<int>& x, const Field& f, int, int) {
    toml::array a;
    for (const int v : x) a.push_back(static_cast<int64_t>(v));
    table_.insert_or_assign(f.key, std::move(a));
  }
  void check(bool, std::string_view, std::string_view) {}

  template <class E>
  void choice(E& x, const Field& f, std::span<const Choice<E>> choices) {
    for (const Choice<E>& c : choices) {
      if (c.value == x) table_.insert_or_assign(f.key, std::string(c.name));
    }
  }
  template <class T>
  void table(T& x, const Field& f) {
    toml::table sub;
    TomlWriter w(sub);
    visit(w, x);
    table_.insert_or_assign(f.key, std::move(sub));
  }
  template <class T>
  void table_list(std::vector<T>& x, const Field& f) {
    toml::array a;
    for (T& item : x) {
      toml::table sub;
      TomlWriter w(sub);
      visit(w, item);
      a.push_back(std::move(sub));
    }
    table_.insert_or_assign(f.key, std::move(a));
  }

 private:
  toml::table& table_;
};

}  // namespace labrador::io
