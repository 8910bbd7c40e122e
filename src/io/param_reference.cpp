#include "io/param_reference.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <sstream>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/fields.hpp"
#include "io/document.hpp"
#include "io/scenario_spec.hpp"
#include "simulation/output_selection.hpp"
#include "simulation/signals.hpp"

namespace labrador::io {
namespace {

std::string number(double x) {
  if (std::isinf(x)) return x < 0 ? "-inf" : "inf";
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

// Display width of UTF-8 text: code points, not bytes ("kg·m²" is 5 wide).
std::size_t width(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

// "[1000, 200000]", "(0, 150]".
std::string interval(const Bounds& b) {
  return (b.min_open ? "(" : "[") + number(b.min) + ", " + number(b.max) + (b.max_open ? ")" : "]");
}

std::string unit_of(Dimension d) { return d == Dimension::dimensionless ? "" : std::string(si_unit(d)); }

// The panel a key is set in (ParamRow::group), by the first prefix it
// starts with: the paper's §5 groups, a vehicle's wheelset, WSP and sander
// parts apart from the rest of the vehicle; the driver's notches and the
// adhesion conditions with the environment that names them.
std::string group_of(std::string_view path) {
  constexpr std::pair<std::string_view, std::string_view> groups[] = {
      {"train.vehicles[].wheelset.", "wheelset"},
      {"train.vehicles[].dynamic_brake.", "wheelset"},
      {"train.vehicles[].wsp.", "wsp"},
      {"train.vehicles[].sander.", "sander"},
      {"train.vehicles[].", "vehicle"},
      {"train.all_vehicles", "vehicle"},
      {"train.sanded_axles", "sander"},
      {"train.", "train"},
      {"environment.", "environment"},
      {"brake_controller.", "environment"},
      {"adhesion_conditions[].", "environment"},
  };
  for (const auto& [prefix, group] : groups) {
    if (path.starts_with(prefix)) return std::string(group);
  }
  return "simulation";  // simulation.*, and the scenario's name
}

class Lister {
 public:
  Lister(std::vector<ParamRow>& rows, std::string path) : rows_(rows), path_(std::move(path)) {}

  void quantity(double& x, const Field& f, Bounds b) { add(f, "quantity", number(x), b); }
  void optional_quantity(std::optional<double>&, const Field& f, Bounds b) { add(f, "quantity", "(not set)", b); }
  void integer(int& x, const Field& f, int min, int max) {
    add(f, "integer", std::to_string(x), between(min, max, ""));
  }
  void flag(bool& x, const Field& f) { add(f, "flag", x ? "true" : "false"); }
  void text(std::string& x, const Field& f) { add(f, "text", "\"" + x + "\""); }
  void text_list(std::vector<std::string>& x, const Field& f) {
    std::string s;
    for (const std::string& e : x) s += (s.empty() ? "" : ", ") + ("\"" + e + "\"");
    add(f, "list", "[" + s + "]");
  }
  void quantity_list(std::vector<double>& x, const Field& f, Bounds b) {
    std::string s;
    for (const double e : x) s += (s.empty() ? "" : ", ") + number(e);
    add(f, "list", "[" + s + "]", b);
  }
  void integer_list(std::vector<int>& x, const Field& f, int min, int max) {
    std::string s;
    for (const int e : x) s += (s.empty() ? "" : ", ") + std::to_string(e);
    add(f, "list", "[" + s + "]", between(min, max, ""));
  }
  void check(bool, std::string_view, std::string_view) {}

  template <class E>
  void choice(E& x, const Field& f, std::span<const Choice<E>> choices) {
    std::string names;
    std::string current;
    for (const Choice<E>& c : choices) {
      names += (names.empty() ? "" : " | ") + std::string(c.name);
      if (c.value == x) current = c.name;
    }
    add(f, "choice", "\"" + current + "\"");
    rows_.back().meaning += " (" + names + ")";
    for (const Choice<E>& c : choices) rows_.back().choices.emplace_back(c.name);
  }
  template <class T>
  void table(T& x, const Field& f) {
    Lister sub(rows_, join(f.key));
    visit(sub, x);
  }
  template <class T>
  void table_list(std::vector<T>&, const Field& f) {
    T item{};
    Lister sub(rows_, join(f.key) + "[]");
    visit(sub, item);
  }
  template <class T>
  void overlay(Node&, const Field& f) {
    add(f, "table", "{}");
  }
  // Keys of T in this table: T's fields listed here, or (named) one row for them.
  template <class T>
  void overlay_here(Node&, const Field& f) {
    if (!f.key.empty()) return add(f, "keys", "");
    T item{};
    visit(*this, item);
  }

 private:
  [[nodiscard]] std::string join(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  void add(const Field& f, std::string kind, std::string def, std::optional<Bounds> range = std::nullopt) {
    std::string path = join(f.key);
    std::string group = group_of(path);
    rows_.push_back({std::move(path),
                     std::move(kind),
                     unit_of(f.dim),
                     std::move(def),
                     range,
                     std::string(f.meaning),
                     std::string(f.source),
                     {},
                     std::move(group)});
  }

  std::vector<ParamRow>& rows_;
  std::string path_;
};

}  // namespace

std::vector<ParamRow> parameter_reference() {
  std::vector<ParamRow> rows;
  ScenarioSpec defaults;
  Lister lister(rows, "");
  visit(lister, defaults);
  return rows;
}

std::string parameter_reference_text() {
  const std::vector<ParamRow> rows = parameter_reference();
  std::size_t path_w = 4;
  std::size_t unit_w = 4;
  std::size_t def_w = 7;
  std::size_t range_w = 5;
  const auto range_text = [](const ParamRow& r) { return r.range ? interval(*r.range) : std::string(); };
  for (const ParamRow& r : rows) {
    path_w = std::max(path_w, width(r.path));
    unit_w = std::max(unit_w, width(r.unit));
    def_w = std::max(def_w, width(r.default_value));
    range_w = std::max(range_w, width(range_text(r)));
  }
  const auto pad = [](const std::string& s, std::size_t w) {
    return s + std::string(w > width(s) ? w - width(s) : 0, ' ');
  };
  std::ostringstream out;
  out << "Scenario parameters: TOML keys, or the same paths in a JSON scenario (a file ending in .json).\n"
      << "Quantities are SI; a string with a unit is also accepted (\"90 mph\").\n"
      << "Values outside a parameter's range are refused; the reason for each range follows its source.\n"
      << "The train is set up in this order: preset, the file's train keys, units, all_vehicles, overrides.\n\n";
  out << pad("key", path_w) << "  " << pad("unit", unit_w) << "  " << pad("default", def_w) << "  "
      << pad("range", range_w) << "  meaning [source] (why this range)\n";
  for (const ParamRow& r : rows) {
    out << pad(r.path, path_w) << "  " << pad(r.unit, unit_w) << "  " << pad(r.default_value, def_w) << "  "
        << pad(range_text(r), range_w) << "  " << r.meaning << " [" << r.source << "]";
    if (r.range && !r.range->reason.empty()) out << " (" << r.range->reason << ")";
    out << "\n";
  }
  out << "\nTime-series signals (simulation.outputs):\n" << output_pattern_help;
  for (const Signal& s : signals()) {
    const char* scope = s.scope == SignalScope::train     ? "train"
                        : s.scope == SignalScope::vehicle ? "vehicle"
                                                          : "wheelset";
    out << "  " << pad(std::string(s.name), 22) << pad(std::string(s.unit), 7) << pad(scope, 9) << s.meaning << "\n";
  }
  return out.str();
}

std::string parameter_reference_json() {
  nlohmann::json j = nlohmann::json::array();
  for (const ParamRow& r : parameter_reference()) {
    nlohmann::json row = {{"key", r.path},        {"kind", r.kind},     {"unit", r.unit},  {"default", r.default_value},
                          {"meaning", r.meaning}, {"source", r.source}, {"group", r.group}};
    if (r.kind == "choice") row["choices"] = r.choices;
    if (r.range) {
      row["range"] = {{"min", r.range->min},           {"max", r.range->max},        {"min_open", r.range->min_open},
                      {"max_open", r.range->max_open}, {"text", interval(*r.range)}, {"reason", r.range->reason}};
    }
    j.push_back(std::move(row));
  }
  return j.dump(2) + "\n";
}

}  // namespace labrador::io
