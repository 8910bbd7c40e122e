#include "io/key_bounds.hpp"

#include <string>
#include <vector>

#include "io/scenario_spec.hpp"

namespace labrador::io {
namespace {

// Walks the field list one path component deeper at each matching table.
class FindBounds {
 public:
  explicit FindBounds(std::vector<std::string> path) : path_(std::move(path)) {}
  std::optional<Bounds> found;

  void quantity(double&, const Field& f, Bounds b) { leaf(f, b); }
  void optional_quantity(std::optional<double>&, const Field& f, Bounds b) { leaf(f, b); }
  void quantity_list(std::vector<double>&, const Field& f, Bounds b) { leaf(f, b); }
  void integer(int&, const Field& f, int min, int max) { leaf(f, between(min, max, "")); }
  void integer_list(std::vector<int>&, const Field& f, int min, int max) { leaf(f, between(min, max, "")); }
  void flag(bool&, const Field&) {}
  void text(std::string&, const Field&) {}
  void text_list(std::vector<std::string>&, const Field&) {}
  void check(bool, std::string_view, std::string_view) {}
  template <class E>
  void choice(E&, const Field&, std::span<const Choice<E>>) {}

  template <class T>
  void table(T& x, const Field& f) {
    if (inner(f)) descend(x);
  }
  template <class T>
  void table_list(std::vector<T>&, const Field& f) {
    T item{};
    if (inner(f)) descend(item);
  }
  template <class T>
  void overlay(Node&, const Field& f) {
    T item{};
    if (inner(f)) descend(item);
  }
  // T's keys at this level of the path.
  template <class T>
  void overlay_here(Node&, const Field&) {
    T item{};
    visit(*this, item);
  }

 private:
  [[nodiscard]] bool inner(const Field& f) const { return depth_ + 1 < path_.size() && f.key == path_[depth_]; }
  void leaf(const Field& f, Bounds b) {
    if (depth_ + 1 == path_.size() && f.key == path_[depth_]) found = b;
  }
  template <class T>
  void descend(T& x) {
    ++depth_;
    visit(*this, x);
    --depth_;
  }

  std::vector<std::string> path_;
  std::size_t depth_ = 0;
};

}  // namespace

std::optional<Bounds> key_bounds(std::string_view key) {
  std::vector<std::string> path;
  std::string part;
  bool in_index = false;
  for (const char c : key) {
    if (c == '[') in_index = true;
    if (!in_index && c != '.') part += c;
    if (c == ']') in_index = false;
    if (c == '.' && !part.empty()) path.push_back(std::move(part)), part.clear();
  }
  if (!part.empty()) path.push_back(part);
  if (path.empty()) return std::nullopt;
  FindBounds finder(std::move(path));
  ScenarioSpec spec;
  visit(finder, spec);
  return finder.found;
}

}  // namespace labrador::io
