#include "studies/study_spec.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "io/toml_document.hpp"

namespace labrador::studies {
namespace {

using io::Node;

Node text_node(std::string s) {
  Node n;
  n.kind = Node::Kind::string;
  n.string = std::move(s);
  return n;
}

Node number_node(double x) {
  Node n;
  n.kind = Node::Kind::floating;
  n.floating = x;
  return n;
}

Node array_node(std::vector<Node> items) {
  Node n;
  n.kind = Node::Kind::array;
  n.items = std::move(items);
  return n;
}

Node drawn_value(const StudyVariable& v, double x) {
  if (v.distribution.kind == DistributionKind::choice) return v.values[static_cast<std::size_t>(x)];
  return unit_value(x, v.unit);
}

constexpr std::string_view distribution_name(DistributionKind k) {
  switch (k) {
    case DistributionKind::uniform:
      return "uniform";
    case DistributionKind::normal:
      return "normal";
    case DistributionKind::lognormal:
      return "lognormal";
    case DistributionKind::triangular:
      return "triangular";
    case DistributionKind::choice:
      return "choice";
  }
  return "";
}

// x ∈ [0, 1] of a sensitivity variable as its value: low to high, or the listed values in order.
Node scaled_value(const StudyVariable& v, double x) {
  if (!v.values.empty()) {
    return v.values[static_cast<std::size_t>(std::lround(x * static_cast<double>(v.values.size() - 1)))];
  }
  return unit_value(round15(v.distribution.a + x * (v.distribution.b - v.distribution.a)), v.unit);
}

Node variable_node(const StudySpec& s, const StudyVariable& v) {
  Node t = io::table_node({});
  t.members.emplace_back("key", text_node(v.key));
  if (!v.also.empty()) {
    std::vector<Node> keys;
    for (const std::string& k : v.also) keys.push_back(text_node(k));
    t.members.emplace_back("also", array_node(std::move(keys)));
  }
  if (!v.unit.empty()) t.members.emplace_back("unit", text_node(v.unit));
  if (s.kind == StudyKind::grid) {
    t.members.emplace_back("values", array_node(v.values));
    return t;
  }
  if (s.kind == StudyKind::optimisation || s.kind == StudyKind::calibration) {
    t.members.emplace_back("min", number_node(v.lower));
    t.members.emplace_back("max", number_node(v.upper));
    t.members.emplace_back("start", number_node(start_value(v)));
    return t;
  }
  if (s.kind == StudyKind::sensitivity) {
    if (!v.values.empty()) {
      t.members.emplace_back("values", array_node(v.values));
    } else {
      t.members.emplace_back("low", number_node(v.distribution.a));
      t.members.emplace_back("high", number_node(v.distribution.b));
    }
    if (v.base) t.members.emplace_back("base", number_node(*v.base));
    return t;
  }
  const Distribution& d = v.distribution;
  t.members.emplace_back("distribution", text_node(std::string(distribution_name(d.kind))));
  const auto put = [&t](const char* key, double x) { t.members.emplace_back(key, number_node(x)); };
  switch (d.kind) {
    case DistributionKind::uniform:
      put("low", d.a), put("high", d.b);
      break;
    case DistributionKind::normal:
      put("mean", d.a), put("standard_deviation", d.b);
      break;
    case DistributionKind::lognormal:
      put("median", d.a), put("sigma", d.b);
      break;
    case DistributionKind::triangular:
      put("low", d.a), put("mode", d.b), put("high", d.c);
      break;
    case DistributionKind::choice: {
      t.members.emplace_back("values", array_node(v.values));
      std::vector<Node> w;
      for (const double x : d.weights) w.push_back(number_node(x));
      t.members.emplace_back("weights", array_node(std::move(w)));
      return t;
    }
  }
  if (d.min > -1e300) put("min", d.min);
  if (d.max < 1e300) put("max", d.max);
  return t;
}

constexpr std::string_view kind_name(StudyKind k) {
  switch (k) {
    case StudyKind::grid:
      return "grid";
    case StudyKind::monte_carlo:
      return "monte_carlo";
    case StudyKind::optimisation:
      return "optimisation";
    case StudyKind::calibration:
      return "calibration";
    case StudyKind::sensitivity:
      return "sensitivity";
    case StudyKind::compare:
      return "compare";
  }
  return "";
}

constexpr std::string_view method_name(Method m) {
  switch (m) {
    case Method::direct:
      return "direct";
    case Method::crs2:
      return "crs2";
    case Method::isres:
      return "isres";
    case Method::cobyla:
      return "cobyla";
    case Method::bobyqa:
      return "bobyqa";
    case Method::nelder_mead:
      return "nelder_mead";
    case Method::nsga2:
      return "nsga2";
  }
  return "";
}

Node table_of(std::vector<std::pair<std::string, Node>> members) {
  Node t = io::table_node({});
  t.members = std::move(members);
  return t;
}

Node integer_node(std::size_t x) {
  Node n;
  n.kind = Node::Kind::integer;
  n.integer = static_cast<std::int64_t>(x);
  return n;
}

// The keys of an optimisation or calibration study.
void put_search(const StudySpec& s, Node& root) {
  const auto tables = [](auto&& items, auto&& table) {
    std::vector<Node> out;
    for (const auto& x : items) out.push_back(table(x));
    return array_node(std::move(out));
  };
  if (s.kind == StudyKind::calibration) {
    const CalibrationSettings& c = s.calibration;
    root.members.emplace_back("measured", text_node(c.measured));
    root.members.emplace_back("time_column", text_node(c.time_column));
    root.members.emplace_back("max_iterations", integer_node(c.max_iterations));
    root.members.emplace_back("signal", tables(c.signals, [](const CalibrationSignal& g) {
                                return table_of({{"column", text_node(g.column)},
                                                 {"simulated", text_node(g.simulated)},
                                                 {"sigma", number_node(g.sigma)}});
                              }));
    return;
  }
  const OptimisationSettings& o = s.optimisation;
  root.members.emplace_back("method", text_node(std::string(method_name(o.method))));
  root.members.emplace_back("max_evaluations", integer_node(o.max_evaluations));
  root.members.emplace_back("tolerance", number_node(o.tolerance));
  root.members.emplace_back("population", integer_node(o.population));
  root.members.emplace_back("generations", integer_node(o.generations));
  root.members.emplace_back("penalty", number_node(o.penalty));
  root.members.emplace_back("objective", tables(o.objectives, [](const Objective& x) {
                              Node t = table_of({{"measure", text_node(x.measure)}});
                              if (x.sense == Sense::target) {
                                t.members.emplace_back("target", number_node(x.target));
                              } else {
                                t.members.emplace_back("sense",
                                                       text_node(x.sense == Sense::minimise ? "minimise" : "maximise"));
                              }
                              return t;
                            }));
  if (o.constraints.empty()) return;
  root.members.emplace_back("constraint", tables(o.constraints, [](const Constraint& c) {
                              Node t = table_of({{"measure", text_node(c.measure)}});
                              if (c.at_most) t.members.emplace_back("max", number_node(*c.at_most));
                              if (c.at_least) t.members.emplace_back("min", number_node(*c.at_least));
                              return t;
                            }));
}

// A configuration's or model variant's table: name and set.
Node settings_node(const NamedSettings& n) {
  Node set = io::table_node({});
  for (const io::Assignment& a : n.set) set.members.emplace_back(a.key, a.value);
  return table_of({{"name", text_node(n.name)}, {"set", set}});
}

}  // namespace

CompareCell compare_cell(const StudySpec& spec, std::size_t run) {
  const std::size_t configurations = spec.configurations.size();
  const std::size_t cell = run % cells_per_draw(spec);
  return {cell % configurations, cell / configurations, run / cells_per_draw(spec)};
}

std::size_t cells_per_draw(const StudySpec& spec) { return spec.configurations.size() * spec.model_variants.size(); }

bool same_key(std::string_view a, std::string_view b) {
  if (a.size() > b.size()) std::swap(a, b);
  return b.starts_with(a) && (b.size() == a.size() || b[a.size()] == '.' || b[a.size()] == '[');
}

std::vector<std::string> keys_kept_by_configuration(const StudySpec& spec, std::size_t configuration,
                                                    std::size_t model_variant) {
  std::vector<std::string> out;
  for (const io::Assignment& b : spec.model_variants[model_variant].set) {
    for (const io::Assignment& a : spec.configurations[configuration].set) {
      if (same_key(a.key, b.key) && std::find(out.begin(), out.end(), b.key) == out.end()) out.push_back(b.key);
    }
  }
  return out;
}

double start_value(const StudyVariable& v) { return v.start.value_or(0.5 * (v.lower + v.upper)); }

double round15(double x) { return std::stod(fmt::format("{:.15g}", x)); }

Node unit_value(double x, const std::string& unit) {
  if (unit.empty()) return number_node(x);
  return text_node(fmt::format("{} {}", x, unit));  // shortest round trip: "40 mph", "0.25 m"
}

SensitivityDesign sensitivity_design(const StudySpec& spec) {
  if (spec.method == SensitivityMethod::morris) {
    return morris_design(spec.variables.size(), spec.trajectories, spec.levels, spec.seed);
  }
  std::vector<double> base;
  for (const StudyVariable& v : spec.variables) {
    const double a = v.distribution.a;
    const double b = v.distribution.b;
    // Listed values: the first; a range: `base`, or midway.
    base.push_back(!v.values.empty() ? 0.0 : v.base ? (*v.base - a) / (b - a) : 0.5);
  }
  return one_at_a_time_design(base);
}

std::vector<std::vector<Node>> study_values(const StudySpec& spec) {
  std::vector<std::vector<Node>> points = study_points(spec);
  if (spec.kind != StudyKind::compare) return points;
  // A compare study's draw k is the same for every configuration and
  // model variant: common random numbers, so differences are paired.
  std::vector<std::vector<Node>> runs;
  for (std::vector<Node>& draw : points) runs.insert(runs.end(), cells_per_draw(spec), draw);
  return runs;
}

std::vector<std::vector<Node>> study_points(const StudySpec& spec) {
  std::vector<std::vector<Node>> runs;
  const std::size_t nv = spec.variables.size();
  if (spec.kind == StudyKind::sensitivity) {
    for (const std::vector<double>& x : sensitivity_design(spec).points) {
      std::vector<Node> row;
      for (std::size_t j = 0; j < nv; ++j) row.push_back(scaled_value(spec.variables[j], x[j]));
      runs.push_back(std::move(row));
    }
    return runs;
  }
  if (spec.kind == StudyKind::monte_carlo || spec.kind == StudyKind::compare) {
    runs.assign(spec.samples, std::vector<Node>(nv));
    for (std::size_t j = 0; j < nv; ++j) {
      const StudyVariable& v = spec.variables[j];
      const std::vector<double> x = sample(v.distribution, spec.seed, j, spec.samples, spec.latin_hypercube);
      for (std::size_t i = 0; i < runs.size(); ++i) runs[i][j] = drawn_value(v, x[i]);
    }
    return runs;
  }
  if (spec.combine == Combine::zip) {
    const std::size_t n = nv == 0 ? 0 : spec.variables.front().values.size();
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<Node> row;
      for (const StudyVariable& v : spec.variables) row.push_back(v.values[i]);
      runs.push_back(std::move(row));
    }
    return runs;
  }
  // Cartesian product, the last key varying fastest.
  std::size_t n = 1;
  for (const StudyVariable& v : spec.variables) n *= v.values.size();
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Node> row(nv);
    std::size_t rest = i;
    for (std::size_t j = nv; j-- > 0;) {
      const std::size_t size = spec.variables[j].values.size();
      row[j] = spec.variables[j].values[rest % size];
      rest /= size;
    }
    runs.push_back(std::move(row));
  }
  return runs;
}

std::string resolved_study_toml(const StudySpec& s, const std::string& base_source) {
  Node root = io::table_node({});
  if (!s.name.empty()) root.members.emplace_back("name", text_node(s.name));
  root.members.emplace_back("base", text_node(s.base));
  root.members.emplace_back("kind", text_node(std::string(kind_name(s.kind))));
  if (s.kind == StudyKind::optimisation || s.kind == StudyKind::calibration) {
    Node seed;
    seed.kind = Node::Kind::integer;
    seed.integer = static_cast<std::int64_t>(s.seed);
    root.members.emplace_back("seed", seed);
    put_search(s, root);
  } else if (s.kind == StudyKind::sensitivity) {
    const bool morris = s.method == SensitivityMethod::morris;
    root.members.emplace_back("method", text_node(morris ? "morris" : "one_at_a_time"));
    if (morris) {
      Node n;
      n.kind = Node::Kind::integer;
      for (const auto& [key, x] :
           {std::pair{"trajectories", s.trajectories}, {"levels", s.levels}, {"seed", std::size_t(s.seed)}}) {
        n.integer = static_cast<std::int64_t>(x);
        root.members.emplace_back(key, n);
      }
    }
  } else if (s.kind == StudyKind::grid) {
    root.members.emplace_back("combine", text_node(s.combine == Combine::product ? "product" : "zip"));
  } else {
    Node samples;
    samples.kind = Node::Kind::integer;
    samples.integer = static_cast<std::int64_t>(s.samples);
    root.members.emplace_back("samples", samples);
    Node seed = samples;
    seed.integer = static_cast<std::int64_t>(s.seed);
    root.members.emplace_back("seed", seed);
    Node lhs;
    lhs.kind = Node::Kind::boolean;
    lhs.boolean = s.latin_hypercube;
    root.members.emplace_back("latin_hypercube", lhs);
  }
  if (s.kind == StudyKind::compare) {
    std::vector<Node> configurations;
    for (const NamedSettings& c : s.configurations) {
      configurations.push_back(settings_node(c));
      if (&c == &s.configurations[s.baseline]) {
        Node yes;
        yes.kind = Node::Kind::boolean;
        yes.boolean = true;
        configurations.back().members.emplace_back("baseline", yes);
      }
    }
    root.members.emplace_back("configuration", array_node(std::move(configurations)));
    std::vector<Node> variants;
    for (const NamedSettings& v : s.model_variants) {
      if (!v.set.empty()) variants.push_back(settings_node(v));  // not the implicit one
    }
    if (!variants.empty()) root.members.emplace_back("model_variant", array_node(std::move(variants)));
  }
  if (s.overrun_limit) root.members.emplace_back("overrun_limit", number_node(*s.overrun_limit));
  if (!s.set.empty()) {
    Node set = io::table_node({});
    for (const io::Assignment& a : s.set) set.members.emplace_back(a.key, a.value);
    root.members.emplace_back("set", set);
  }
  std::vector<Node> vary;
  for (const StudyVariable& v : s.variables) vary.push_back(variable_node(s, v));
  root.members.emplace_back("vary", array_node(std::move(vary)));
  std::ostringstream out;
  out << "# Resolved study written by labrador: every default written out, ranges listed,\n"
      << "# overrun_limit in m. Base scenario read from: " << base_source << "\n\n"
      << io::toml_text(root) << "\n";
  return out.str();
}

}  // namespace labrador::studies
