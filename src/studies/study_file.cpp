// Reading a study file: the study's own keys, checked as strictly as a
// scenario's (unknown keys, types and values are errors naming the key).
// The keys of a study are few and some hold any TOML value (grid values,
// choices), which the field list cannot describe, so they are read here by
// hand.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <span>
#include <sstream>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "core/units.hpp"
#include "io/document_reader.hpp"
#include "io/input_error.hpp"
#include "io/key_bounds.hpp"
#include "io/scenario_library.hpp"
#include "io/scenario_loader.hpp"
#include "io/toml_document.hpp"
#include "studies/study_limits.hpp"
#include "studies/study_spec.hpp"
#include "studies/summary_measures.hpp"

namespace labrador::studies {
namespace {

using io::Node;

constexpr std::string_view grid_keys = "values, or from and to with step or count";

// One table of the study file: typed reads of its keys, each taken once; finish() reports the rest.
class TableReader {
 public:
  TableReader(const Node& table, std::string path, std::vector<io::InputProblem>& problems)
      : table_(table), path_(std::move(path)), problems_(problems) {}

  const Node* take(std::string_view key) {
    known_.emplace(key);
    return table_.find(key);
  }
  bool has(std::string_view key) const { return table_.find(key) != nullptr; }

  void report(const Node* n, std::string_view key, std::string expected) {
    problems_.push_back(io::problem_at(n, table_, key_path(key), std::move(expected)));
  }

  std::optional<std::string> text(std::string_view key) {
    const Node* n = take(key);
    if (!n) return std::nullopt;
    if (n->kind != Node::Kind::string) {
      report(n, key, "a string");
      return std::nullopt;
    }
    return n->string;
  }

  std::optional<double> number(std::string_view key) {
    const Node* n = take(key);
    if (!n) return std::nullopt;
    if (n->kind == Node::Kind::floating && std::isfinite(n->floating)) return n->floating;
    if (n->kind == Node::Kind::integer) return static_cast<double>(n->integer);
    report(n, key, "a finite number");
    return std::nullopt;
  }

  std::optional<std::int64_t> integer(std::string_view key, std::int64_t min) {
    const Node* n = take(key);
    if (!n) return std::nullopt;
    if (n->kind == Node::Kind::integer && n->integer >= min) return n->integer;
    report(n, key, "an integer ≥ " + std::to_string(min));
    return std::nullopt;
  }

  std::optional<bool> flag(std::string_view key) {
    const Node* n = take(key);
    if (!n) return std::nullopt;
    if (n->kind == Node::Kind::boolean) return n->boolean;
    report(n, key, "true or false");
    return std::nullopt;
  }

  // One of `choices` by name; false when absent or reported.
  template <class E, std::size_t N>
  bool choice(std::string_view key, E& x, const Choice<E> (&choices)[N]) {
    const Node* n = take(key);
    if (!n) return false;
    std::string names;
    ClosestName closest(n->kind == Node::Kind::string ? n->string : "");
    for (const Choice<E>& c : choices) {
      if (n->kind == Node::Kind::string && n->string == c.name) {
        x = c.value;
        return true;
      }
      names += (names.empty() ? "\"" : ", \"") + std::string(c.name) + "\"";
      closest.consider(c.name);
    }
    report(n, key, "one of " + names);
    if (const auto near = closest.best()) problems_.back().suggestion = "\"" + *near + "\"";
    return false;
  }

  // Keys an unknown one is compared with before all the others: a
  // distribution's own, so that `mean` under a lognormal is offered `median`.
  void prefer(std::span<const std::string_view> keys) { preferred_ = keys; }

  // Unknown keys, each with the known key closest to it ("did you mean").
  void finish() {
    for (const auto& [key, value] : table_.members) {
      if (known_.count(key) != 0) continue;
      report(&value, key, "a key of a study (docs/studies.md) known here: " + known_names());
      io::InputProblem& p = problems_.back();
      p.value.clear();
      p.problem = "unknown key";
      std::optional<std::string> near = closest_name(key, preferred_);
      if (!near) near = closest_name(key, known_);
      if (near) p.suggestion = "'" + *near + "'";
    }
  }

  [[nodiscard]] std::string known_names() const {
    std::string names;
    for (const std::string& k : known_) names += (names.empty() ? "" : ", ") + k;
    return names;
  }

  [[nodiscard]] std::string key_path(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  [[nodiscard]] const Node& table() const { return table_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  const Node& table_;
  std::string path_;
  std::vector<io::InputProblem>& problems_;
  std::set<std::string, std::less<>> known_;
  std::span<const std::string_view> preferred_;
};

constexpr Choice<DistributionKind> distributions[] = {
    {"uniform", DistributionKind::uniform, "low, high"},
    {"normal", DistributionKind::normal, "mean, standard_deviation"},
    {"lognormal", DistributionKind::lognormal, "median, sigma (of ln x)"},
    {"triangular", DistributionKind::triangular, "low, mode, high"},
    {"choice", DistributionKind::choice, "values, weights"}};
// The keys of each distribution, in the order of `distributions`.
constexpr std::string_view uniform_keys[] = {"low", "high"};
constexpr std::string_view normal_keys[] = {"mean", "standard_deviation"};
constexpr std::string_view lognormal_keys[] = {"median", "sigma"};
constexpr std::string_view triangular_keys[] = {"low", "mode", "high"};
constexpr std::string_view choice_keys[] = {"values", "weights"};
constexpr std::span<const std::string_view> distribution_keys[] = {uniform_keys, normal_keys, lognormal_keys,
                                                                   triangular_keys, choice_keys};
constexpr Choice<StudyKind> kinds[] = {{"grid", StudyKind::grid, "listed or ranged values"},
                                       {"monte_carlo", StudyKind::monte_carlo, "random samples"},
                                       {"optimisation", StudyKind::optimisation, "best values within bounds"},
                                       {"calibration", StudyKind::calibration, "values fitted to a measured run"},
                                       {"sensitivity", StudyKind::sensitivity, "one at a time or Morris"},
                                       {"compare", StudyKind::compare, "configurations on shared draws"}};
constexpr Choice<Method> methods[] = {{"direct", Method::direct, "NLopt DIRECT-L, global, deterministic"},
                                      {"crs2", Method::crs2, "NLopt CRS2-LM, global, seeded"},
                                      {"isres", Method::isres, "NLopt ISRES, global, seeded"},
                                      {"cobyla", Method::cobyla, "NLopt COBYLA, local"},
                                      {"bobyqa", Method::bobyqa, "NLopt BOBYQA, local"},
                                      {"nelder_mead", Method::nelder_mead, "NLopt Nelder-Mead, local"},
                                      {"nsga2", Method::nsga2, "pagmo NSGA-II, several objectives, seeded"}};
constexpr Choice<Sense> senses[] = {{"minimise", Sense::minimise, "smallest"},
                                    {"maximise", Sense::maximise, "largest"}};
constexpr Choice<SensitivityMethod> sensitivity_methods[] = {
    {"morris", SensitivityMethod::morris, "Morris elementary effects"},
    {"one_at_a_time", SensitivityMethod::one_at_a_time, "each key alone at low and high (tornado)"}};
constexpr Choice<Combine> combines[] = {{"product", Combine::product, "every combination"},
                                        {"zip", Combine::zip, "the i-th value of every key together"}};

// `[set]`: nested tables down to values, or quoted dotted keys ("environment.adhesion[1].mu0" = 0.05).
void read_set(const Node& table, const std::string& prefix, std::vector<io::Assignment>& out) {
  for (const auto& [key, value] : table.members) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (value.is_table()) {
      read_set(value, path, out);
    } else {
      out.push_back({path, value});
    }
  }
}

// A grid range: from, to with step or count, both ends included, of at most
// `max_values` values (what the study's other keys leave of its runs):
// counted before any is made, so that a step of 1e-12 allocates nothing.
std::vector<double> range_values(TableReader& r, std::vector<io::InputProblem>& problems, double max_values) {
  const std::size_t before = problems.size();
  const std::optional<double> from = r.number("from");
  const std::optional<double> to = r.number("to");
  const std::optional<double> step = r.number("step");
  const std::optional<std::int64_t> count = r.integer("count", 2);
  if (problems.size() != before) return {};
  if (!from || !to || step.has_value() == count.has_value()) {
    r.report(nullptr, "from", "from and to with one of step or count");
    return {};
  }
  if (step && (*step <= 0.0 || *to < *from)) {
    r.report(r.take("step"), "step", "a step > 0 with to ≥ from");
    return {};
  }
  if (!std::isfinite(*to - *from)) {
    r.report(r.take("to"), "to", "a range whose width to − from is a finite number");
    return {};
  }
  // Evenly spaced from `from` to exactly `to` when step divides the range.
  const double intervals = step ? (*to - *from) / *step : static_cast<double>(*count - 1);
  const double whole = std::round(intervals);
  const bool even = std::abs(intervals - whole) < 1e-9 * std::max(1.0, whole);
  const double values = (even ? whole : std::floor(intervals)) + 1;
  if (!(values <= max_values)) {
    const char* key = step ? "step" : "count";
    r.report(r.take(key), key,
             fmt::format("a range of at most {:.0f} values, what a study of at most {:.0f} runs leaves this key; this "
                         "one has {:.0f}",
                         std::floor(max_values), max_study_runs, values));
    return {};
  }
  const auto n = static_cast<std::size_t>(values);
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = round15(even ? (n == 1 ? *from : *from + (*to - *from) * static_cast<double>(i) / static_cast<double>(n - 1))
                        : *from + *step * static_cast<double>(i));
  }
  return v;
}

void read_distribution(TableReader& r, StudyVariable& v, std::vector<io::InputProblem>& problems) {
  Distribution& d = v.distribution;
  if (!r.choice("distribution", d.kind, distributions)) return;
  const std::string name(distributions[static_cast<std::size_t>(d.kind)].name);
  r.prefer(distribution_keys[static_cast<std::size_t>(d.kind)]);
  const std::size_t before = problems.size();
  const auto need = [&](std::string_view key) {
    const std::optional<double> x = r.number(key);
    if (!x && problems.size() == before) r.report(nullptr, key, "a number (" + name + " needs it)");
    return x.value_or(0.0);
  };
  switch (d.kind) {
    case DistributionKind::uniform:
      d.a = need("low");
      d.b = need("high");
      if (problems.size() == before && !(d.a < d.b && std::isfinite(d.b - d.a)))
        r.report(r.take("high"), "high", "high > low, with high − low a finite number");
      break;
    case DistributionKind::normal:
      d.a = need("mean");
      d.b = need("standard_deviation");
      if (problems.size() == before && !(d.b > 0)) r.report(r.take("standard_deviation"), "standard_deviation", "> 0");
      break;
    case DistributionKind::lognormal:
      d.a = need("median");
      d.b = need("sigma");
      if (problems.size() == before && !(d.a > 0 && d.b > 0))
        r.report(r.take("sigma"), "sigma", "median > 0 and sigma > 0");
      break;
    case DistributionKind::triangular:
      d.a = need("low");
      d.b = need("mode");
      d.c = need("high");
      if (problems.size() == before && !(d.a <= d.b && d.b <= d.c && d.a < d.c && std::isfinite(d.c - d.a))) {
        r.report(r.take("mode"), "mode", "low ≤ mode ≤ high, low < high, high − low a finite number");
      }
      break;
    case DistributionKind::choice: {
      const Node* values = r.take("values");
      if (!values || !values->is_array() || values->items.empty()) {
        return r.report(values, "values", "a non-empty array of the values to choose from");
      }
      v.values = values->items;
      d.weights.assign(v.values.size(), 1.0);
      if (const Node* w = r.take("weights")) {
        bool ok = w->is_array() && w->items.size() == v.values.size();
        double total = 0.0;
        for (std::size_t i = 0; ok && i < w->items.size(); ++i) {
          const Node& e = w->items[i];
          const double x = e.kind == Node::Kind::integer ? static_cast<double>(e.integer) : e.floating;
          ok = (e.kind == Node::Kind::integer || e.kind == Node::Kind::floating) && x >= 0 && std::isfinite(x);
          d.weights[i] = x;
          total += x;
        }
        if (!ok || !(total > 0)) r.report(w, "weights", "one number ≥ 0 per value, not all 0");
      }
      return;
    }
  }
  if (const auto lo = r.number("min")) d.min = *lo;
  if (const auto hi = r.number("max")) d.max = *hi;
  // Within the key's own bounds too, where the draw is in SI (no unit); just
  // inside an open bound, which the value itself may not take.
  if (const std::optional<Bounds> b = v.unit.empty() ? io::key_bounds(v.key) : std::nullopt) {
    d.min = std::max(d.min, b->min_open ? std::nextafter(b->min, b->max) : b->min);
    d.max = std::min(d.max, b->max_open ? std::nextafter(b->max, b->min) : b->max);
  }
  if (d.min > d.max) r.report(r.take("max"), "max", "max ≥ min, within the key's bounds");
}

// An optimised or fitted key: min < max (in `unit`), start within them.
void read_bounds(TableReader& r, StudyVariable& v, std::vector<io::InputProblem>& problems) {
  const std::size_t before = problems.size();
  const std::optional<double> lo = r.number("min");
  const std::optional<double> hi = r.number("max");
  v.start = r.number("start");
  if (problems.size() != before) return;
  if (!lo || !hi || !(*lo < *hi && std::isfinite(*hi - *lo)))
    return r.report(r.take("max"), "max", "min and max, the bounds, with min < max and max − min a finite number");
  v.lower = *lo;
  v.upper = *hi;
  if (v.start && !(*v.start >= v.lower && *v.start <= v.upper)) r.report(r.take("start"), "start", "min ≤ start ≤ max");
}

// A measure of the run, by its runs.csv column name.
std::string read_measure(TableReader& r) {
  const std::optional<std::string> m = r.text("measure");
  const std::vector<std::string> names = measure_names();
  if (m && std::find(names.begin(), names.end(), *m) != names.end()) return *m;
  r.report(r.take("measure"), "measure",
           "a measure of the run as runs.csv names it (docs/studies.md), e.g. \"stopping_distance_m\"");
  return {};
}

Objective read_objective(TableReader& r) {
  Objective o;
  o.measure = read_measure(r);
  r.choice("sense", o.sense, senses);
  if (const auto t = r.number("target")) {
    if (r.has("sense")) r.report(r.take("target"), "target", "sense or target, not both");
    o.sense = Sense::target;
    o.target = *t;
  }
  r.finish();
  return o;
}

Constraint read_constraint(TableReader& r) {
  Constraint c;
  c.measure = read_measure(r);
  c.at_most = r.number("max");
  c.at_least = r.number("min");
  if (!c.at_most && !c.at_least) r.report(nullptr, "max", "max and/or min: the bound on the measure");
  r.finish();
  return c;
}

CalibrationSignal read_signal(TableReader& r) {
  CalibrationSignal g;
  const auto column = r.text("column");
  const auto simulated = r.text("simulated");
  if (!column || !simulated)
    r.report(nullptr, "column", "column (of the measured CSV) and simulated (a recorded signal or \"distance\")");
  g.column = column.value_or("");
  g.simulated = simulated.value_or("");
  if (const auto sigma = r.number("sigma")) {
    g.sigma = *sigma;
    if (!(g.sigma > 0)) r.report(r.take("sigma"), "sigma", "a standard deviation > 0");
  }
  r.finish();
  return g;
}

// Each table of the array `key` ([[objective]], …) read by `read`.
template <class T, class Read>
std::vector<T> read_tables(TableReader& top, std::string_view key, std::vector<io::InputProblem>& problems, Read read) {
  std::vector<T> out;
  const Node* list = top.take(key);
  if (!list) return out;
  if (!list->is_array()) {
    top.report(list, key, "an array of tables ([[" + std::string(key) + "]])");
    return out;
  }
  for (std::size_t i = 0; i < list->items.size(); ++i) {
    const std::string path = std::string(key) + "[" + std::to_string(i) + "]";
    if (!list->items[i].is_table()) {
      problems.push_back(io::problem_at(&list->items[i], top.table(), path, "a table"));
      continue;
    }
    TableReader r(list->items[i], path, problems);
    out.push_back(read(r));
  }
  return out;
}

// The keys of an optimisation or a calibration study.
void read_search(TableReader& r, StudySpec& s, std::vector<io::InputProblem>& problems) {
  OptimisationSettings& o = s.optimisation;
  o.objectives = read_tables<Objective>(r, "objective", problems, read_objective);
  o.constraints = read_tables<Constraint>(r, "constraint", problems, read_constraint);
  o.method = o.objectives.size() > 1 ? Method::nsga2 : Method::direct;
  const bool chosen = r.choice("method", o.method, methods);
  if (const auto n = r.integer("max_evaluations", 1)) o.max_evaluations = static_cast<std::size_t>(*n);
  if (const auto n = r.integer("population", 8)) o.population = static_cast<std::size_t>(*n);
  if (const auto n = r.integer("generations", 1)) o.generations = static_cast<std::size_t>(*n);
  if (const auto x = r.number("tolerance")) {
    o.tolerance = *x;
    if (!(*x > 0)) r.report(r.take("tolerance"), "tolerance", "a relative change > 0 (e.g. 1e-3)");
  }
  if (const auto x = r.number("penalty")) {
    o.penalty = *x;
    if (!(*x >= 0)) r.report(r.take("penalty"), "penalty", "objective units ≥ 0 per unit of relative violation");
  }
  CalibrationSettings& c = s.calibration;
  c.signals = read_tables<CalibrationSignal>(r, "signal", problems, read_signal);
  if (const auto m = r.text("measured")) c.measured = *m;
  if (const auto t = r.text("time_column")) c.time_column = *t;
  if (const auto n = r.integer("max_iterations", 1)) c.max_iterations = static_cast<std::size_t>(*n);
  if (!problems.empty()) return;
  if (s.kind == StudyKind::calibration) {
    if (c.measured.empty()) r.report(nullptr, "measured", "the measured run: a CSV file beside the study file");
    if (c.signals.empty()) r.report(nullptr, "signal", "one [[signal]] or more: the measured columns to fit");
    return;
  }
  if (o.objectives.empty()) r.report(nullptr, "objective", "one [[objective]] or more: the measures to optimise");
  if (chosen && (o.method == Method::nsga2) != (o.objectives.size() > 1)) {
    r.report(r.take("method"), "method", "nsga2 for several objectives, an NLopt method for one");
  }
  if (o.method == Method::nsga2 && o.population % 4 != 0) {
    r.report(r.take("population"), "population", "a multiple of 4 (NSGA-II)");
  }
}

// A sensitivity key: `values` in order, or `low` and `high` with an optional `base`.
void read_sensitivity_range(TableReader& r, StudyVariable& v, std::vector<io::InputProblem>& problems) {
  if (const Node* values = r.take("values")) {
    if (!values->is_array() || values->items.size() < 2) {
      r.report(values, "values", "an array of two values or more");
    } else {
      v.values = values->items;
    }
    if (r.has("low")) r.report(r.take("low"), "low", "values or low and high, not both");
    return;
  }
  const std::size_t before = problems.size();
  const std::optional<double> low = r.number("low");
  const std::optional<double> high = r.number("high");
  v.base = r.number("base");
  if (problems.size() != before) return;
  if (!low || !high || !(*low < *high && std::isfinite(*high - *low)))
    return r.report(r.take("high"), "high", "low and high, high > low with high − low a finite number (or values)");
  v.distribution.a = *low;
  v.distribution.b = *high;
  if (v.base && !(*v.base >= *low && *v.base <= *high)) r.report(r.take("base"), "base", "low ≤ base ≤ high");
}

StudyVariable read_variable(const Node& table, const std::string& path, StudyKind kind, double max_values,
                            std::vector<io::InputProblem>& problems) {
  TableReader r(table, path, problems);
  StudyVariable v;
  if (const auto key = r.text("key")) {
    v.key = *key;
    v.origin = table.find("key")->origin;
  } else if (!r.has("key")) {
    r.report(nullptr, "key", "the scenario key that varies (e.g. \"environment.adhesion[1].mu0\")");
  }
  if (const Node* also = r.take("also")) {
    const bool strings = also->is_array() && std::all_of(also->items.begin(), also->items.end(),
                                                         [](const Node& n) { return n.kind == Node::Kind::string; });
    if (strings) {
      for (const Node& n : also->items) v.also.push_back(n.string);
    } else {
      r.report(also, "also", "an array of scenario keys that take the same value");
    }
  }
  v.unit = r.text("unit").value_or("");
  if (kind == StudyKind::grid) {
    if (r.has("distribution")) r.report(r.take("distribution"), "distribution", std::string(grid_keys) + " (a grid)");
    if (const Node* values = r.take("values")) {
      if (!values->is_array() || values->items.empty()) {
        r.report(values, "values", "a non-empty array of values");
      } else {
        v.values = values->items;
      }
      if (r.has("from")) r.report(r.take("from"), "from", "values or a range, not both");
    } else {
      for (const double x : range_values(r, problems, max_values)) v.values.push_back(unit_value(x, v.unit));
    }
  } else if (kind == StudyKind::optimisation || kind == StudyKind::calibration) {
    read_bounds(r, v, problems);
  } else if (kind == StudyKind::sensitivity) {
    read_sensitivity_range(r, v, problems);
  } else if (!r.has("distribution")) {
    r.report(nullptr, "distribution", "a distribution (a Monte Carlo study)");
  } else {
    read_distribution(r, v, problems);
  }
  r.finish();
  return v;
}

// Each key varied by one [[vary]] only (as its key or in its `also`), and
// not given by [set] too: two values for one key in every run contradict
// each other, and whichever came last would win unseen.
void check_keys_varied_once(const StudySpec& s, const Node& vary, std::vector<io::InputProblem>& problems) {
  std::vector<std::pair<std::string, std::size_t>> seen;  // key, its vary's index
  for (std::size_t i = 0; i < s.variables.size(); ++i) {
    const StudyVariable& v = s.variables[i];
    const std::string path = "vary[" + std::to_string(i) + "]";
    std::vector<std::string> keys = v.also;
    keys.insert(keys.begin(), v.key);
    for (const std::string& key : keys) {
      const Node* at = vary.items[i].find(key == v.key ? "key" : "also");
      const std::string where = path + (key == v.key ? ".key" : ".also");
      const auto twice = std::find_if(seen.begin(), seen.end(), [&](const auto& k) { return k.first == key; });
      if (twice != seen.end()) {
        problems.push_back(
            io::problem_at(at, vary.items[i], where,
                           "a key varied once; vary[" + std::to_string(twice->second) + "] varies '" + key + "' too"));
      } else if (std::any_of(s.set.begin(), s.set.end(), [&](const io::Assignment& a) { return a.key == key; })) {
        problems.push_back(
            io::problem_at(at, vary.items[i], where, "a key that [set] does not also give; [set] gives '" + key + "'"));
      }
      seen.emplace_back(key, i);
    }
  }
}

// A [[configuration]] or [[model_variant]]: its name, the keys it sets and,
// for a configuration, whether it is the baseline.
struct SettingsEntry {
  NamedSettings settings;
  std::optional<bool> baseline;
  std::string path;  // "configuration[2]"
  const Node* table = nullptr;
};

SettingsEntry read_settings(TableReader& r, bool configuration) {
  SettingsEntry e;
  e.path = r.path();
  e.table = &r.table();
  if (const auto name = r.text("name"); name && !name->empty()) {
    e.settings.name = *name;
  } else if (!r.has("name") || name) {
    r.report(r.take("name"), "name", "a name (text, not empty) for the tables it is written in");
  }
  const Node* set = r.take("set");
  if (set && set->is_table()) {
    read_set(*set, "", e.settings.set);
  } else if (set) {
    r.report(set, "set", "a table of the scenario keys this sets and their values");
  }
  if (!configuration && e.settings.set.empty()) {
    r.report(set, "set", "a model variant that changes something: a table of the scenario keys it sets");
  }
  if (configuration) e.baseline = r.flag("baseline");
  r.finish();
  return e;
}

// What a compare study's configurations and model variants may not be:
// nameless twins, identical, or overlapping the varied keys. A key both a
// configuration and a model variant set is allowed: the configuration's
// value is run in that cell, and the verdict says so (docs/compare.md).
void check_compare_entries(const StudySpec& s, const std::vector<SettingsEntry>& configurations,
                           const std::vector<SettingsEntry>& variants, std::vector<io::InputProblem>& problems) {
  const auto at = [&](const SettingsEntry& e, const Node* n, const std::string& key, std::string expected) {
    problems.push_back(io::problem_at(n, *e.table, e.path + "." + key, std::move(expected)));
  };
  const auto settings_text = [](const NamedSettings& n) {
    std::vector<std::string> keys;
    for (const io::Assignment& a : n.set) keys.push_back(a.key + "=" + io::node_text(a.value));
    std::sort(keys.begin(), keys.end());
    std::string out;
    for (const std::string& k : keys) out += k + "\n";
    return out;
  };
  for (const std::vector<SettingsEntry>* list : {&configurations, &variants}) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      const SettingsEntry& e = (*list)[i];
      for (std::size_t j = 0; j < i; ++j) {
        const SettingsEntry& other = (*list)[j];
        if (e.settings.name == other.settings.name) {
          at(e, e.table->find("name"), "name", "a name of its own; " + other.path + " is named that too");
        } else if (settings_text(e.settings) == settings_text(other.settings)) {
          at(e, e.table->find("set"), "set",
             "settings of its own; " + other.path + " sets the same keys to the same values");
        }
      }
      for (const io::Assignment& a : e.settings.set) {
        for (const StudyVariable& v : s.variables) {
          std::vector<std::string> keys = v.also;
          keys.push_back(v.key);
          for (const std::string& key : keys) {
            if (same_key(a.key, key)) {
              at(e, &a.value, "set." + a.key,
                 "a key no [[vary]] draws: '" + key + "' is varied, the same in every configuration's draw");
            }
          }
        }
      }
    }
  }
}

// A compare study's [[configuration]] (two or more, one baseline) and [[model_variant]] tables.
void read_compare(TableReader& r, StudySpec& s, std::vector<io::InputProblem>& problems) {
  const auto entries = [&](std::string_view key, bool configuration) {
    return read_tables<SettingsEntry>(r, key, problems,
                                      [&](TableReader& t) { return read_settings(t, configuration); });
  };
  const std::vector<SettingsEntry> configurations = entries("configuration", true);
  const std::vector<SettingsEntry> variants = entries("model_variant", false);
  if (configurations.size() < 2) {
    return r.report(r.take("configuration"), "configuration",
                    "two [[configuration]] tables or more, each a name and the keys it sets, the first or the one "
                    "with baseline = true the baseline");
  }
  std::vector<std::size_t> marked, unmarked;
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    s.configurations.push_back(configurations[i].settings);
    if (configurations[i].baseline.value_or(false)) marked.push_back(i);
    if (configurations[i].baseline == false) unmarked.push_back(i);
  }
  if (marked.size() > 1) {
    const SettingsEntry& second = configurations[marked[1]];
    problems.push_back(io::problem_at(second.table->find("baseline"), *second.table, second.path + ".baseline",
                                      "one baseline; " + configurations[marked[0]].path + " is marked baseline too"));
  } else if (marked.empty() && unmarked.size() == configurations.size()) {
    r.report(r.take("configuration"), "configuration",
             "a baseline: baseline = true in one configuration (or no baseline key: the first is the baseline)");
  }
  // Marked, else the first not marked baseline = false.
  for (std::size_t i = 0; marked.empty() && i < configurations.size(); ++i) {
    if (configurations[i].baseline != false) marked.push_back(i);
  }
  s.baseline = marked.empty() ? 0 : marked.front();
  for (const SettingsEntry& v : variants) s.model_variants.push_back(v.settings);
  // No variant given: one, the model as the base scenario has it.
  if (s.model_variants.empty()) s.model_variants.push_back({"base model", {}});
  check_compare_entries(s, configurations, variants, problems);
}

// The key that sets the number of runs, as study_runs() counts them: a
// grid's key with the most values, samples, trajectories, …
io::InputProblem runs_key(const StudySpec& s, const Node& root) {
  std::string key = "vary";
  switch (s.kind) {
    case StudyKind::grid: {
      const auto most = std::max_element(s.variables.begin(), s.variables.end(), [](const auto& a, const auto& b) {
        return a.values.size() < b.values.size();
      });
      key += "[" + std::to_string(most - s.variables.begin()) + "]";
      const Node& table = root.find("vary")->items[static_cast<std::size_t>(most - s.variables.begin())];
      key += table.find("values") ? ".values" : table.find("step") ? ".step" : ".count";
      break;
    }
    case StudyKind::monte_carlo:
    case StudyKind::compare:
      key = "samples";
      break;
    case StudyKind::sensitivity:
      if (s.method == SensitivityMethod::morris) key = "trajectories";
      break;
    case StudyKind::optimisation: {
      const OptimisationSettings& o = s.optimisation;
      key = o.method != Method::nsga2           ? "max_evaluations"
            : o.population >= o.generations + 1 ? "population"
                                                : "generations";
      break;
    }
    case StudyKind::calibration:
      key = "max_iterations";
      break;
  }
  return io::problem_at(io::locate(root, key), root, key, "");
}

}  // namespace

StudySpec read_study_text(std::string_view toml, const std::string& source) {
  const Node root = io::parse_toml_document(toml, source);
  std::vector<io::InputProblem> problems;
  TableReader r(root, "", problems);
  StudySpec s;
  s.name = r.text("name").value_or("");
  if (const auto base = r.text("base")) {
    s.base = *base;
  } else if (!r.has("base")) {
    r.report(nullptr, "base", "the base scenario: a file, or a built-in name such as \"class158-leaf-patch\"");
  }
  if (!r.has("kind")) {
    r.report(nullptr, "kind",
             "\"grid\", \"monte_carlo\", \"optimisation\", \"calibration\", \"sensitivity\" or \"compare\"");
  }
  // Every other key's meaning depends on the kind: a misspelt one is the one problem to report.
  if (r.has("kind") && !r.choice("kind", s.kind, kinds)) throw io::InputError(std::move(problems));
  // `method` is the optimiser's for an optimisation (read_search).
  if (s.kind == StudyKind::sensitivity) r.choice("method", s.method, sensitivity_methods);
  if (const auto n = r.integer("trajectories", 2)) s.trajectories = static_cast<std::size_t>(*n);
  if (const Node* p = r.take("levels")) {
    if (p->kind == Node::Kind::integer && p->integer >= 2 && p->integer % 2 == 0) {
      s.levels = static_cast<std::size_t>(p->integer);
    } else {
      r.report(p, "levels", "an even integer ≥ 2 (Morris grid levels)");
    }
  }
  r.choice("combine", s.combine, combines);
  if (const auto samples = r.integer("samples", 1)) s.samples = static_cast<std::size_t>(*samples);
  if (const auto seed = r.integer("seed", 0)) s.seed = static_cast<std::uint64_t>(*seed);
  s.latin_hypercube = r.flag("latin_hypercube").value_or(false);
  if (const Node* limit = r.take("overrun_limit")) {
    try {
      if (limit->kind == Node::Kind::string) {
        s.overrun_limit = parse_quantity(limit->string, Dimension::length);
      } else if (limit->kind == Node::Kind::floating || limit->kind == Node::Kind::integer) {
        s.overrun_limit = limit->kind == Node::Kind::integer ? static_cast<double>(limit->integer) : limit->floating;
      } else {
        r.report(limit, "overrun_limit", io::describe_quantity(Dimension::length));
      }
    } catch (const UnitError& e) {
      r.report(limit, "overrun_limit", e.what());
    }
    // NaN would compare false with every stop: a probability of 0, silently.
    if (s.overrun_limit && !(std::isfinite(*s.overrun_limit) && *s.overrun_limit > 0)) {
      r.report(limit, "overrun_limit", "a stopping distance > 0, a finite number (\"650 m\")");
      s.overrun_limit.reset();
    }
  }
  if (const Node* set = r.take("set")) {
    if (set->is_table()) {
      read_set(*set, "", s.set);
    } else {
      r.report(set, "set", "a table of scenario keys and the values every run gives them");
    }
  }
  if (const Node* vary = r.take("vary"); vary && vary->is_array() && !vary->items.empty()) {
    double runs = 1.0;  // of a grid's product, so far
    for (std::size_t i = 0; i < vary->items.size(); ++i) {
      const std::string path = "vary[" + std::to_string(i) + "]";
      if (!vary->items[i].is_table()) {
        problems.push_back(io::problem_at(&vary->items[i], root, path, "a table ([[vary]])"));
        continue;
      }
      const double room = s.combine == Combine::product ? max_study_runs / runs : max_study_runs;
      s.variables.push_back(read_variable(vary->items[i], path, s.kind, room, problems));
      runs *= std::max<double>(1.0, static_cast<double>(s.variables.back().values.size()));
    }
    if (s.variables.size() == vary->items.size()) check_keys_varied_once(s, *vary, problems);
  } else {
    r.report(vary, "vary", "one [[vary]] table or more: the keys that vary");
  }
  if (s.kind == StudyKind::optimisation || s.kind == StudyKind::calibration) read_search(r, s, problems);
  if (s.kind == StudyKind::compare) read_compare(r, s, problems);
  r.finish();
  if (problems.empty() && s.kind == StudyKind::monte_carlo && s.samples == 0) {
    r.report(nullptr, "samples", "the number of runs of a Monte Carlo study (an integer ≥ 1)");
  }
  if (problems.empty() && s.kind == StudyKind::compare && s.samples < 2) {
    r.report(r.take("samples"), "samples", "the number of draws each configuration runs (an integer ≥ 2)");
  }
  if (problems.empty() && s.kind == StudyKind::grid && s.combine == Combine::zip) {
    for (const StudyVariable& v : s.variables) {
      if (v.values.size() != s.variables.front().values.size()) {
        r.report(nullptr, "combine", "as many values for every key when they are zipped");
        break;
      }
    }
  }
  if (!problems.empty()) throw io::InputError(std::move(problems));
  s.runs_set_by = runs_key(s, root);
  return s;
}

StudySpec read_study_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    io::InputProblem p;
    p.file = path.string();
    p.problem = "cannot read the file";
    p.expected = "a readable study file (TOML)";
    throw io::InputError({p});
  }
  std::ostringstream text;
  text << in.rdbuf();
  return read_study_text(text.str(), path.string());
}

std::optional<BaseScenario> builtin_base_scenario(const std::string& name) {
  const io::LibraryEntry* entry = io::find_library_entry(name);
  if (entry == nullptr || entry->kind == io::LibraryKind::preset || entry->kind == io::LibraryKind::study) return {};
  const std::string source = "scenarios/" + std::string(entry->path) + " (built in)";
  return BaseScenario{io::parse_toml_document(entry->text, source), source};
}

BaseScenario find_base_scenario(const std::string& base, const std::filesystem::path& study_dir) {
  const std::filesystem::path file = study_dir / base;
  if (std::filesystem::is_regular_file(file)) return {io::read_scenario_document(file), file.string()};
  if (std::optional<BaseScenario> builtin = builtin_base_scenario(base)) return std::move(*builtin);
  io::InputProblem p;
  p.key = "base";
  p.value = "\"" + base + "\"";
  p.problem = "no such file beside the study file and no such built-in scenario";
  p.expected = "a scenario file, or a built-in scenario of labrador list: " + io::runnable_names();
  throw io::InputError({p});
}

}  // namespace labrador::studies
