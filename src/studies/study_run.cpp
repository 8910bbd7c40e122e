#include "studies/study_run.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "io/input_error.hpp"
#include "io/results.hpp"
#include "io/scenario_loader.hpp"
#include "simulation/summary.hpp"
#include "studies/batch.hpp"
#include "studies/study_statistics.hpp"
#include "studies/summary_measures.hpp"

namespace labrador::studies {
namespace {

// The shortest text that reads back to the same double; empty for NaN.
std::string number_text(double x) {
  if (std::isnan(x)) return "";
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, x).ptr;
  return {buf, end};
}

// RFC 4180: quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// A varied value as a cell: strings without their TOML quotes ("60 mph").
std::string input_text(const io::Node& n) { return n.kind == io::Node::Kind::string ? n.string : io::node_text(n); }

std::vector<io::Assignment> run_edits(const StudySpec& spec, const std::vector<io::Node>& values) {
  std::vector<io::Assignment> edits = spec.set;
  for (std::size_t j = 0; j < spec.variables.size(); ++j) edits.push_back({spec.variables[j].key, values[j]});
  return edits;
}

}  // namespace

StudyResults run_study(const StudySpec& spec, const BaseScenario& base, unsigned threads,
                       const std::function<void(std::size_t finished)>& done) {
  StudyResults r;
  r.measures = measure_names();
  r.inputs = study_values(spec);
  const std::size_t n = r.inputs.size();
  r.ends.resize(n);
  r.values.resize(n);
  parallel_for(
      n, threads,
      [&](std::size_t i) {
        io::Node doc = base.document;
        io::LoadedScenario loaded;
        try {
          io::assign_all(doc, run_edits(spec, r.inputs[i]));
          loaded = io::load_scenario_document(doc, base.source);
        } catch (const io::InputError& e) {
          std::vector<io::InputProblem> problems = e.problems();
          for (io::InputProblem& p : problems) p.problem = "run " + std::to_string(i + 1) + ": " + p.problem;
          throw io::InputError(std::move(problems));
        }
        const RunResult result = labrador::run(loaded.model);
        const RunSummary summary = summarise(loaded.model, result);
        r.ends[i] = result.reason;
        r.values[i] = measure_values(summary);
      },
      done);
  return r;
}

std::string runs_csv(const StudySpec& spec, const StudyResults& r) {
  std::string out = "run";
  for (const StudyVariable& v : spec.variables) out += "," + csv_field(v.key);
  out += ",end";
  for (const std::string& m : r.measures) out += "," + m;
  out += "\n";
  for (std::size_t i = 0; i < r.values.size(); ++i) {
    out += std::to_string(i + 1);
    for (const io::Node& x : r.inputs[i]) out += "," + csv_field(input_text(x));
    out += ",";
    out += end_reason_name(r.ends[i]);
    for (const double x : r.values[i]) out += "," + number_text(x);
    out += "\n";
  }
  return out;
}

std::string statistics_csv(const StudyResults& r) {
  std::string out = "measure,count,mean,standard_deviation,p5,p50,p95,p99\n";
  std::vector<double> column(r.values.size());
  for (std::size_t k = 0; k < r.measures.size(); ++k) {
    for (std::size_t i = 0; i < r.values.size(); ++i) column[i] = r.values[i][k];
    const MeasureStatistics s = measure_statistics(column);
    out += r.measures[k] + "," + std::to_string(s.count);
    for (const double x : {s.mean, s.standard_deviation, s.p5, s.p50, s.p95, s.p99}) out += "," + number_text(x);
    out += "\n";
  }
  return out;
}

std::string overrun_csv(const StudySpec& spec, const StudyResults& r) {
  const auto at = std::find(r.measures.begin(), r.measures.end(), "stopping_distance_m");
  const auto k = static_cast<std::size_t>(at - r.measures.begin());
  std::vector<bool> exceeds;
  for (const std::vector<double>& row : r.values) exceeds.push_back(row[k] > *spec.overrun_limit);
  std::string out = "runs,overruns,probability,wilson95_lower,wilson95_upper,overrun_limit_m\n";
  for (const Proportion& p : convergence(exceeds)) {
    out += std::to_string(p.trials) + "," + std::to_string(p.successes) + "," + number_text(p.estimate) + "," +
           number_text(p.lower) + "," + number_text(p.upper) + "," + number_text(*spec.overrun_limit) + "\n";
  }
  return out;
}

void write_study(const std::filesystem::path& dir, bool force, const StudySpec& spec, const BaseScenario& base,
                 const StudyResults& r) {
  const auto text = [](std::string s) { return [s = std::move(s)](std::ostream& o) { o << s; }; };
  std::vector<io::OutputFile> files = {{"runs.csv", text(runs_csv(spec, r))},
                                       {"statistics.csv", text(statistics_csv(r))},
                                       {"study.resolved.toml", text(resolved_study_toml(spec, base.source))}};
  if (spec.overrun_limit) files.push_back({"overrun.csv", text(overrun_csv(spec, r))});
  io::write_directory(dir, force, files);
}

}  // namespace labrador::studies
