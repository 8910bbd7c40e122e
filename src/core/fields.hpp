// core/fields.hpp — the one list of parameters.
//
// Every parameter struct has a free function `visit(V& v, Params& p)` that
// names each field once: key, dimension (SI unit), meaning and source, with
// its bounds; the default is the struct member's initialiser. Visitors walk
// that list to read scenario documents strictly (io/document_reader), echo
// the resolved scenario (io/document_writer), print `labrador params`
// (io/param_reference) and, later, build GUI forms. The pattern is Drake's
// Serialize/Visit; see docs/architecture.md. The io visitors also provide
// overlay<T>() and overlay_here<T>() for the scenario spec (io/scenario_spec.hpp).
//
// A visitor provides:
//   quantity(double&, const Field&, Bounds)          a number in SI (units accepted at the edge)
//   integer(int&, const Field&, int min, int max)
//   flag(bool&, const Field&)
//   text(std::string&, const Field&)
//   text_list(std::vector<std::string>&, const Field&)
//   choice(E&, const Field&, std::span<const Choice<E>>)
//   table(T&, const Field&)                          a nested struct with its own visit()
//   table_list(std::vector<T>&, const Field&)        an array of such structs
//   optional_quantity(std::optional<double>&, const Field&, Bounds)   absent unless given
//   quantity_list(std::vector<double>&, const Field&, Bounds)
//   integer_list(std::vector<int>&, const Field&, int min, int max)
//   check(bool ok, std::string_view key, std::string_view expected)   a cross-field rule
#pragma once

#include <cmath>
#include <string_view>

#include "core/units.hpp"

namespace labrador {

struct Field {
  std::string_view key;
  Dimension dim = Dimension::dimensionless;
  std::string_view meaning;
  std::string_view source;
};

// Admissible interval of a quantity, with the physical reason for it (shown
// by `labrador params`, docs/bounds.md and every out-of-range message).
// Every interval is finite: no bound accepts an infinite or NaN value, so a
// scenario can never give `inf` where a number is meant. Open ends exclude
// the bound itself.
struct Bounds {
  double min = 0.0;
  double max = 0.0;
  bool min_open = false;
  bool max_open = false;
  std::string_view reason;

  [[nodiscard]] bool contains(double x) const noexcept {
    return std::isfinite(x) && (min_open ? x > min : x >= min) && (max_open ? x < max : x <= max);
  }
};

// [lo, hi]
constexpr Bounds between(double lo, double hi, std::string_view reason) noexcept {
  return {lo, hi, false, false, reason};
}
// (lo, hi]: a quantity that must exceed lo (usually a strictly positive one).
constexpr Bounds above(double lo, double hi, std::string_view reason) noexcept { return {lo, hi, true, false, reason}; }

template <class E>
struct Choice {
  std::string_view name;
  E value;
  std::string_view meaning;
};

}  // namespace labrador
