#include "studies/optimisation.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <tuple>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "io/output_directory.hpp"
#include "io/scenario_loader.hpp"
#include "studies/optimisation_nsga2.hpp"
#include "studies/study_report.hpp"
#include "studies/summary_measures.hpp"

namespace labrador::studies {
namespace {

// What NLopt and pagmo get for a run that lacks the measure (NaN): worse than any run.
constexpr double unusable = 1e30;

nlopt::algorithm nlopt_algorithm(Method m) {
  switch (m) {
    case Method::direct:
      return nlopt::GN_DIRECT_L;
    case Method::crs2:
      return nlopt::GN_CRS2_LM;
    case Method::isres:
      return nlopt::GN_ISRES;
    case Method::cobyla:
      return nlopt::LN_COBYLA;
    case Method::bobyqa:
      return nlopt::LN_BOBYQA;
    case Method::nelder_mead:
      return nlopt::LN_NELDERMEAD;
    case Method::nsga2:
      break;
  }
  return nlopt::LN_COBYLA;
}

std::size_t measure_index(const std::vector<std::string>& names, const std::string& measure) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), measure) - names.begin());
}

// How far past its limit a measure is, as a fraction of |limit| (of 1 for a limit of 0).
double relative_excess(double excess, double limit) {
  return std::max(0.0, excess) / (limit != 0.0 ? std::abs(limit) : 1.0);
}

double violation(const Constraint& c, double m) {
  if (std::isnan(m)) return 1.0;
  double v = 0.0;
  if (c.at_most) v += relative_excess(m - *c.at_most, *c.at_most);
  if (c.at_least) v += relative_excess(*c.at_least - m, *c.at_least);
  return v;
}

// The evaluations of a search: each batch of points is run as a zipped grid
// study of the same keys and recorded in the order of the points; points an
// interrupted run saved are answered from it (studies/optimisation_resume.hpp).
class Search {
 public:
  Search(const StudySpec& spec, const BaseScenario& base, unsigned threads, const SearchControl& control,
         const SavedRuns& saved)
      : spec_(spec), base_(base), threads_(threads), control_(control), saved_(saved) {
    result.runs = in_memory_results();
    for (const Objective& o : spec.optimisation.objectives)
      objective_at_.push_back(measure_index(result.runs.measures, o.measure));
    for (const Constraint& c : spec.optimisation.constraints)
      constraint_at_.push_back(measure_index(result.runs.measures, c.measure));
  }

  // Throws SearchStopped, the finished points recorded, when a stop left some unrun.
  std::vector<std::vector<double>> evaluate(const std::vector<std::vector<double>>& points) {
    StudySpec batch = spec_;
    batch.kind = StudyKind::grid;
    batch.combine = Combine::zip;
    std::vector<std::vector<double>> xs;
    for (const std::vector<double>& u : points) {
      std::vector<double> x(u.size());
      for (std::size_t j = 0; j < u.size(); ++j) {
        const StudyVariable& v = spec_.variables[j];
        x[j] = v.lower + std::clamp(u[j], 0.0, 1.0) * (v.upper - v.lower);
        batch.variables[j].values.push_back(unit_value(x[j], v.unit));
      }
      xs.push_back(std::move(x));
    }
    StudyResults runs = unfinished_results(batch, false);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (const StudyRow* row = saved_.find(xs[i])) {
        record_run(runs, i, *row);
      }
    }
    const std::size_t before = result.x.size();
    run_study(batch, base_, threads_, runs, control_.stop, [&](std::size_t finished) {
      if (control_.done) control_.done(before + finished);
    });
    std::vector<std::vector<double>> penalised;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!runs.finished[i]) continue;
      const std::span<const double> m = runs.row(i);
      double excess = 0.0;
      for (std::size_t k = 0; k < constraint_at_.size(); ++k)
        excess += violation(spec_.optimisation.constraints[k], m[constraint_at_[k]]);
      std::vector<double> f;
      for (std::size_t k = 0; k < objective_at_.size(); ++k)
        f.push_back(objective_value(spec_.optimisation.objectives[k], m[objective_at_[k]]));
      std::vector<double> p = f;
      for (double& y : p) y = std::isnan(y) ? unusable : y + spec_.optimisation.penalty * excess;
      penalised.push_back(std::move(p));
      result.x.push_back(xs[i]);
      result.objectives.push_back(std::move(f));
      result.violation.push_back(excess);
      result.runs.append(runs.inputs_of(i), runs.ends[i], m);
    }
    if (penalised.size() < points.size()) throw SearchStopped();
    if (control_.done) control_.done(result.x.size());
    return penalised;
  }

  OptimisationResult result;

 private:
  const StudySpec& spec_;
  const BaseScenario& base_;
  unsigned threads_;
  const SearchControl& control_;
  const SavedRuns& saved_;
  std::vector<std::size_t> objective_at_;
  std::vector<std::size_t> constraint_at_;
};

bool is_local(Method m) { return m == Method::cobyla || m == Method::bobyqa || m == Method::nelder_mead; }

struct NloptData {
  const Evaluate* evaluate;
  std::size_t budget;  // max_evaluations: CRS2 and ISRES would run their first population past it
  std::size_t used = 0;
  std::exception_ptr error;
};

double nlopt_objective(const std::vector<double>& u, std::vector<double>&, void* data) {
  auto* d = static_cast<NloptData*>(data);
  if (d->used++ == d->budget) throw nlopt::forced_stop();
  try {
    return (*d->evaluate)({u}).front().front();
  } catch (...) {
    d->error = std::current_exception();  // NLopt would swallow it: kept, rethrown after optimize()
    throw nlopt::forced_stop();
  }
}

void nlopt_search(const StudySpec& spec, const Evaluate& evaluate) {
  const OptimisationSettings& o = spec.optimisation;
  const auto n = static_cast<unsigned>(spec.variables.size());
  nlopt::opt opt(nlopt_algorithm(o.method), n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(static_cast<int>(o.max_evaluations));
  opt.set_xtol_rel(o.tolerance);
  if (is_local(o.method)) {
    opt.set_ftol_rel(o.tolerance);
    opt.set_initial_step(std::vector<double>(n, 0.25));  // a quarter of each range: steps well above the WSP's jumps
  }
  nlopt::srand(o.method == Method::direct ? 0 : spec.seed);  // CRS2, ISRES: the study's seed
  NloptData data{&evaluate, o.max_evaluations, 0, nullptr};
  opt.set_min_objective(nlopt_objective, &data);
  std::vector<double> u;
  for (const StudyVariable& v : spec.variables) u.push_back((start_value(v) - v.lower) / (v.upper - v.lower));
  double f = 0.0;
  try {
    opt.optimize(u, f);
  } catch (const nlopt::forced_stop&) {
  } catch (const nlopt::roundoff_limited&) {  // the history so far stands
  }
  if (data.error) std::rethrow_exception(data.error);
}

// One objective: the best feasible evaluation. Several: the front, and as
// `best` its knee — the point nearest the ideal (each objective's best on
// the front) with the objectives scaled to their range on the front.
void choose(const OptimisationSettings& o, OptimisationResult& r) {
  std::vector<bool> feasible;
  for (const double v : r.violation) feasible.push_back(v == 0.0);
  const auto least_violation = [&r] {
    return static_cast<std::size_t>(std::min_element(r.violation.begin(), r.violation.end()) - r.violation.begin());
  };
  if (o.objectives.size() > 1) {
    r.pareto = non_dominated(r.objectives, feasible);
    std::sort(r.pareto.begin(), r.pareto.end(), [&r](std::size_t a, std::size_t b) {
      return std::tie(r.objectives[a], a) < std::tie(r.objectives[b], b);
    });
    if (r.pareto.empty()) {
      r.best = least_violation();
      return;
    }
    const std::size_t m = o.objectives.size();
    std::vector<double> lo(m, std::numeric_limits<double>::infinity()), hi(m, -lo[0]);
    for (const std::size_t i : r.pareto) {
      for (std::size_t k = 0; k < m; ++k)
        lo[k] = std::min(lo[k], r.objectives[i][k]), hi[k] = std::max(hi[k], r.objectives[i][k]);
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (const std::size_t i : r.pareto) {
      double d = 0.0;
      for (std::size_t k = 0; k < m; ++k)
        d += std::pow(hi[k] > lo[k] ? (r.objectives[i][k] - lo[k]) / (hi[k] - lo[k]) : 0.0, 2);
      if (d < nearest) nearest = d, r.best = i;
    }
    return;
  }
  bool any = false;
  for (std::size_t i = 0; i < r.objectives.size(); ++i) {
    if (!feasible[i] || std::isnan(r.objectives[i][0])) continue;
    if (!any || r.objectives[i][0] < r.objectives[r.best][0]) r.best = i;
    any = true;
  }
  if (!any) r.best = least_violation();
}

std::string point_cells(const std::vector<double>& x) {
  std::string out;
  for (const double y : x) out += "," + number_text(y);
  return out;
}

// The measures evaluations.csv shows: each objective's and constraint's.
std::vector<std::string> shown_measures(const OptimisationSettings& o) {
  std::vector<std::string> out;
  for (const Objective& x : o.objectives) out.push_back(x.measure);
  for (const Constraint& c : o.constraints) out.push_back(c.measure);
  return out;
}

std::string evaluations_header(const StudySpec& spec) {
  std::string out = "evaluation" + key_header(spec) + ",feasible,violation";
  for (const std::string& m : shown_measures(spec.optimisation)) out += "," + m;
  return out;
}

// evaluations.csv and pareto.csv: a row per evaluation with its keys, feasibility and the measures that matter.
std::string evaluations_csv(const StudySpec& spec, const OptimisationResult& r, const std::vector<std::size_t>& rows) {
  std::vector<std::size_t> at;
  for (const std::string& m : shown_measures(spec.optimisation)) at.push_back(measure_index(r.runs.measures, m));
  std::string out = evaluations_header(spec) + "\n";
  for (const std::size_t i : rows) {
    out += std::to_string(i + 1) + point_cells(r.x[i]) + (r.violation[i] == 0.0 ? ",1," : ",0,") +
           number_text(r.violation[i]);
    for (const std::size_t k : at) out += "," + number_text(r.runs.row(i)[k]);
    out += "\n";
  }
  return out;
}

// The front's first two objectives, the columns the report's figure plots.
std::string front_csv(const StudySpec& spec, const OptimisationResult& r) {
  const std::vector<Objective>& o = spec.optimisation.objectives;
  const std::size_t a = measure_index(r.runs.measures, o[0].measure);
  const std::size_t b = measure_index(r.runs.measures, o[1].measure);
  std::string out = o[0].measure + "," + o[1].measure + "\n";
  for (const std::size_t i : r.pareto) {
    out += number_text(r.runs.row(i)[a]) + "," + number_text(r.runs.row(i)[b]) + "\n";
  }
  return out;
}

}  // namespace

double objective_value(const Objective& o, double measure) {
  switch (o.sense) {
    case Sense::minimise:
      return measure;
    case Sense::maximise:
      return -measure;
    case Sense::target:
      return std::abs(measure - o.target);
  }
  return measure;
}

std::vector<std::size_t> non_dominated(const std::vector<std::vector<double>>& values, const std::vector<bool>& keep) {
  const auto dominates = [](const std::vector<double>& a, const std::vector<double>& b) {
    bool better = false;
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (a[k] > b[k]) return false;
      better = better || a[k] < b[k];
    }
    return better;
  };
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!keep[i] || std::any_of(values[i].begin(), values[i].end(), [](double y) { return std::isnan(y); })) continue;
    // Dominated, or the same values as an earlier point (NSGA-II runs copies of a point again).
    bool dominated = false;
    for (std::size_t j = 0; j < values.size() && !dominated; ++j) {
      dominated = keep[j] && (dominates(values[j], values[i]) || (j < i && values[j] == values[i]));
    }
    if (!dominated) front.push_back(i);
  }
  return front;
}

OptimisationResult optimise(const StudySpec& spec, const BaseScenario& base, unsigned threads,
                            const SearchControl& control, const SavedRuns& saved) {
  Search search(spec, base, threads, control, saved);
  const Evaluate evaluate = [&search](const std::vector<std::vector<double>>& points) {
    return search.evaluate(points);
  };
  try {
    if (spec.optimisation.method == Method::nsga2) {
      nsga2_search(spec.optimisation, spec.variables.size(), spec.seed, evaluate);
    } else {
      nlopt_search(spec, evaluate);
    }
  } catch (const SearchStopped&) {
    search.result.complete = false;
  }
  if (!search.result.x.empty()) choose(spec.optimisation, search.result);
  return std::move(search.result);
}

SavedRuns read_saved_evaluations(const std::filesystem::path& dir, const StudySpec& spec, const BaseScenario& base) {
  check_resumed_study(dir, spec, base);
  const std::filesystem::path file = dir / "evaluations.csv";
  const std::vector<std::vector<double>> rows = read_number_table(file, evaluations_header(spec));
  // The inputs of runs.csv are those of each evaluation's keys, which the
  // table below checks row by row.
  StudyResults runs = in_memory_results();
  std::vector<std::vector<double>> xs;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::size_t p = spec.variables.size();
    if (rows[i].size() < p + 1 || rows[i][0] != static_cast<double>(i + 1)) {
      resume_error(file, static_cast<int>(i + 2), "is not evaluation " + std::to_string(i + 1),
                   "the evaluations in order, each with its keys");
    }
    xs.emplace_back(rows[i].begin() + 1, rows[i].begin() + static_cast<std::ptrdiff_t>(p + 1));
    std::vector<io::Node> inputs;
    for (std::size_t j = 0; j < p; ++j) inputs.push_back(unit_value(xs.back()[j], spec.variables[j].unit));
    runs.inputs.push_back(std::move(inputs));
  }
  runs.ends.resize(xs.size());
  runs.values.resize(xs.size() * runs.kept.size());
  runs.finished.resize(xs.size());
  read_runs_table(dir / "runs.csv", spec, runs);
  SavedRuns saved;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (runs.finished[i]) saved.add(xs[i], StudyRow{runs.ends[i], {runs.row(i).begin(), runs.row(i).end()}});
  }
  return saved;
}

std::string key_header(const StudySpec& spec) {
  std::string out;
  for (const StudyVariable& v : spec.variables) out += "," + v.key + (v.unit.empty() ? "" : " [" + v.unit + "]");
  return out;
}

io::LoadedScenario load_point(const StudySpec& spec, const BaseScenario& base, const std::vector<double>& x) {
  io::Node doc = base.document;
  std::vector<io::Assignment> edits = spec.set;
  for (std::size_t j = 0; j < x.size(); ++j)
    edits.push_back({spec.variables[j].key, unit_value(x[j], spec.variables[j].unit)});
  io::assign_all(doc, edits);
  return io::load_scenario_document(doc, base.source);
}

std::string point_scenario_toml(const StudySpec& spec, const BaseScenario& base, const std::vector<double>& x) {
  return io::resolved_scenario_toml(load_point(spec, base, x).scenario, base.source);
}

void write_optimisation(const std::filesystem::path& dir, bool force, const StudySpec& spec, const BaseScenario& base,
                        const OptimisationResult& r, const std::string& resume) {
  const auto text = [](std::string s) { return [s = std::move(s)](std::ostream& o) { o << s; }; };
  std::vector<std::size_t> all(r.x.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  std::vector<io::OutputFile> files = {{"runs.csv", text(runs_csv(spec, r.runs))},
                                       {"evaluations.csv", text(evaluations_csv(spec, r, all))},
                                       {"study.resolved.toml", text(resolved_study_toml(spec, base.source))}};
  if (!r.complete) {
    files.push_back({"INCOMPLETE", text(incomplete_search_text(r.x.size(), resume))});
    if (!r.x.empty()) {
      files.push_back({"best_so_far.csv", text(evaluations_csv(spec, r, {r.best}))});
      files.push_back({"best_so_far.toml", text(point_scenario_toml(spec, base, r.x[r.best]))});
    }
    io::write_directory(dir, force, files);
    return;
  }
  files.push_back({"best.csv", text(evaluations_csv(spec, r, {r.best}))});
  files.push_back({"best.toml", text(point_scenario_toml(spec, base, r.x[r.best]))});
  const bool front = spec.optimisation.objectives.size() > 1;
  if (front) files.push_back({"pareto.csv", text(evaluations_csv(spec, r, r.pareto))});
  // The report of every study (studies/study_report.hpp), with the front.
  const std::vector<ReportFigure> figures = report_figures(spec, r.runs, front ? front_csv(spec, r) : "");
  files.push_back({"report.html", text(report_html(spec, r.runs, figures))});
  for (const ReportFigure& f : figures) files.push_back({"figure-" + f.name + ".svg", text(f.svg)});
  io::write_directory(dir, force, files);
}

std::string optimisation_summary(const StudySpec& spec, const OptimisationResult& r) {
  std::string out = fmt::format("{} evaluations; best (evaluation {}{}):", r.x.size(), r.best + 1,
                                r.violation[r.best] == 0.0 ? "" : ", NO FEASIBLE EVALUATION: least violation");
  for (std::size_t j = 0; j < spec.variables.size(); ++j) {
    out += fmt::format(" {} = {}{}{}", spec.variables[j].key, r.x[r.best][j], spec.variables[j].unit.empty() ? "" : " ",
                       spec.variables[j].unit);
  }
  const std::vector<std::string>& names = r.runs.measures;
  for (const Objective& o : spec.optimisation.objectives) {
    out += fmt::format("; {} = {}", o.measure, r.runs.row(r.best)[measure_index(names, o.measure)]);
  }
  if (!r.pareto.empty()) out += fmt::format("; Pareto front of {}", r.pareto.size());
  return out;
}

}  // namespace labrador::studies
