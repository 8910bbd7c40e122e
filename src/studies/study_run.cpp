#include "studies/study_run.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "io/input_error.hpp"
#include "io/results.hpp"
#include "io/scenario_loader.hpp"
#include "simulation/summary.hpp"
#include "simulation/utilisation.hpp"
#include "studies/batch.hpp"
#include "studies/compare.hpp"
#include "studies/compare_report.hpp"
#include "studies/runs_hdf5.hpp"
#include "studies/study_report.hpp"
#include "studies/study_statistics.hpp"
#include "studies/summary_measures.hpp"

namespace labrador::studies {

void resume_error(const std::filesystem::path& file, int line, std::string problem, std::string expected) {
  io::InputProblem p;
  p.file = file.string();
  p.line = line;
  p.column = line > 0 ? 1 : 0;
  p.problem = std::move(problem);
  p.expected = std::move(expected);
  throw io::InputError({p});
}

std::string number_text(double x) {
  if (std::isnan(x)) return "";
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, x).ptr;
  return {buf, end};
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

namespace {

// [set], a compare study's model variant and configuration, then the varied keys.
std::vector<io::Assignment> run_edits(const StudySpec& spec, std::size_t index, const std::vector<io::Node>& values) {
  std::vector<io::Assignment> edits = spec.set;
  if (spec.kind == StudyKind::compare) {
    const CompareCell cell = compare_cell(spec, index);
    for (const NamedSettings* n : {&spec.model_variants[cell.model_variant], &spec.configurations[cell.configuration]})
      edits.insert(edits.end(), n->set.begin(), n->set.end());
  }
  for (std::size_t j = 0; j < spec.variables.size(); ++j) {
    io::Node value = values[j];
    // A value ranged or drawn is nowhere in the file: its problems are its [[vary]]'s.
    if (value.origin.file.empty()) value.origin = spec.variables[j].origin;
    edits.push_back({spec.variables[j].key, value});
    for (const std::string& key : spec.variables[j].also) edits.push_back({key, value});
  }
  return edits;
}

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) resume_error(file, 0, "cannot be read", "the output directory of an interrupted study (--resume)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

constexpr std::array all_end_reasons = {EndReason::standstill, EndReason::time_limit, EndReason::distance_limit,
                                        EndReason::non_finite, EndReason::cancelled};

}  // namespace

std::string row_start(const StudyResults& r, std::size_t i) {
  std::string out = std::to_string(i + 1);
  if (!r.cells.empty()) out += "," + r.cells[i % r.cells.size()] + "," + std::to_string(i / r.cells.size() + 1);
  for (const io::Node& x : r.inputs_of(i)) out += "," + csv_field(input_text(x));
  return out + ",";
}

StudyRow parse_row(std::string_view rest, std::size_t measures, const std::filesystem::path& file, int line) {
  StudyRow row;
  std::vector<std::string_view> cells;
  for (std::size_t at = 0;;) {
    const std::size_t comma = rest.find(',', at);
    cells.push_back(rest.substr(at, comma == std::string_view::npos ? std::string_view::npos : comma - at));
    if (comma == std::string_view::npos) break;
    at = comma + 1;
  }
  if (cells.size() != measures + 1)
    resume_error(file, line, "has " + std::to_string(cells.size()) + " cells after the inputs",
                 std::to_string(measures + 1) + ": the end reason and every measure");
  const auto reason = std::find_if(all_end_reasons.begin(), all_end_reasons.end(),
                                   [&](EndReason e) { return cells[0] == end_reason_name(e); });
  if (reason == all_end_reasons.end() || *reason == EndReason::cancelled) {
    resume_error(file, line, "end reason '" + std::string(cells[0]) + "'",
                 "standstill, time_limit, distance_limit or non_finite");
  }
  row.end = *reason;
  for (std::size_t k = 1; k < cells.size(); ++k) {
    double x = std::nan("");
    if (!cells[k].empty()) {
      const auto [end, ec] = std::from_chars(cells[k].data(), cells[k].data() + cells[k].size(), x);
      if (ec != std::errc{} || end != cells[k].data() + cells[k].size()) {
        resume_error(file, line, "cell '" + std::string(cells[k]) + "'", "a number or an empty cell");
      }
    }
    row.values.push_back(x);
  }
  return row;
}

namespace {

std::string row_text(const StudyResults& r, std::size_t i, EndReason end, std::span<const double> values) {
  std::string out = row_start(r, i);
  out += end_reason_name(end);
  for (const double x : values) out += "," + number_text(x);
  return out;
}

}  // namespace

std::string input_text(const io::Node& n) { return n.kind == io::Node::Kind::string ? n.string : io::node_text(n); }

std::size_t StudyResults::finished_count() const noexcept {
  return static_cast<std::size_t>(std::count(finished.begin(), finished.end(), 1));
}

std::size_t StudyResults::kept_index(std::string_view name) const {
  std::size_t k = 0;
  while (k < kept.size() && measures[kept[k]] != name) ++k;
  return k;
}

std::vector<double> StudyResults::column(std::size_t k) const {
  std::vector<double> out(size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = values[i * kept.size() + k];
  return out;
}

void StudyResults::append(std::vector<io::Node> run_inputs, EndReason end, std::span<const double> measure_values) {
  inputs.push_back(std::move(run_inputs));
  ends.push_back(end);
  values.insert(values.end(), measure_values.begin(), measure_values.end());
  finished.push_back(1);
}

std::string runs_header(const StudySpec& spec) {
  std::string out = spec.kind == StudyKind::compare ? "run,configuration,model_variant,draw" : "run";
  for (const StudyVariable& v : spec.variables) out += "," + csv_field(v.key);
  out += ",end";
  for (const std::string& m : measure_names()) out += "," + m;
  return out;
}

StudyResults in_memory_results() {
  StudyResults r;
  r.measures = measure_names();
  for (std::size_t k = 0; k < r.measures.size(); ++k) r.kept.push_back(k);
  return r;
}

StudyResults unfinished_results(const StudySpec& spec, bool streamed) {
  StudyResults r = in_memory_results();
  r.inputs = study_points(spec);
  if (spec.kind == StudyKind::compare) {
    r.runs_per_input = cells_per_draw(spec);
    for (std::size_t c = 0; c < r.runs_per_input; ++c) {
      const CompareCell cell = compare_cell(spec, c);
      r.cells.push_back(csv_field(spec.configurations[cell.configuration].name) + "," +
                        csv_field(spec.model_variants[cell.model_variant].name));
    }
    // What compare_configurations reads: the stopping distance and the compared means.
    const auto index = [&](std::string_view name) {
      return static_cast<std::size_t>(std::find(r.measures.begin(), r.measures.end(), name) - r.measures.begin());
    };
    r.kept = {index("stopping_distance_m")};
    for (const ComparedMeasure& m : compared_measures) r.kept.push_back(index(m.measure));
  }
  const std::size_t runs = r.inputs.size() * r.runs_per_input;
  r.ends.resize(runs);
  r.values.resize(runs * r.kept.size());
  r.finished.resize(runs);
  if (streamed) r.table = std::make_shared<RunsTable>(runs_header(spec), runs);
  return r;
}

namespace {

// Run `run`'s end reason and kept measures, and that it is finished.
void keep_run(StudyResults& r, std::size_t run, const StudyRow& row) {
  r.ends[run] = row.end;
  for (std::size_t k = 0; k < r.kept.size(); ++k) r.values[run * r.kept.size() + k] = row.values[r.kept[k]];
  r.finished[run] = 1;
}

}  // namespace

void record_run(StudyResults& r, std::size_t run, const StudyRow& row) {
  if (r.table) r.table->add(run, row_text(r, run, row.end, row.values));
  keep_run(r, run, row);
}

io::LoadedScenario load_run(const StudySpec& spec, const BaseScenario& base, const std::vector<io::Node>& inputs,
                            std::size_t index) {
  io::Node doc = base.document;
  try {
    io::assign_all(doc, run_edits(spec, index, inputs));
    return io::load_scenario_document(doc, base.source);
  } catch (const io::InputError& e) {
    std::vector<io::InputProblem> problems = e.problems();
    for (io::InputProblem& p : problems) {
      p.problem = "run " + std::to_string(index + 1) + (p.problem.empty() ? "" : ": " + p.problem);
      // A key the base scenario does not know is the study file's mistake, at its [[vary]]'s `key`.
      for (const StudyVariable& v : spec.variables) {
        if (p.key == v.key && !v.origin.file.empty()) {
          p.file = v.origin.file;
          p.line = v.origin.line;
          p.column = v.origin.column;
        }
      }
    }
    throw io::InputError(std::move(problems));
  }
}

StudyRow run_of_study(const StudySpec& spec, const BaseScenario& base, const std::vector<io::Node>& inputs,
                      std::size_t index, std::stop_token stop) {
  io::LoadedScenario loaded = load_run(spec, base, inputs, index);
  // The summary reads the time series only for its adhesion utilisation: a
  // run records what that reads of the scenario's outputs, and no more.
  std::erase_if(loaded.model.outputs, [](const Column& c) { return !read_by_adhesion_utilisation(c); });
  RunOptions options;
  options.stop = std::move(stop);
  const RunResult result = labrador::run(loaded.model, options);
  if (result.reason == EndReason::cancelled) return {EndReason::cancelled, {}};
  return {result.reason, measure_values(summarise(loaded.model, result))};
}

void run_study(const StudySpec& spec, const BaseScenario& base, unsigned threads, StudyResults& r, std::stop_token stop,
               const std::function<void(std::size_t finished)>& done) {
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < r.finished.size(); ++i) {
    if (!r.finished[i]) todo.push_back(i);
  }
  const std::size_t before = r.finished.size() - todo.size();
  parallel_for(
      todo.size(), threads,
      [&](std::size_t t) {
        const std::size_t i = todo[t];
        if (stop.stop_requested()) return;
        const StudyRow row = run_of_study(spec, base, r.inputs_of(i), i, stop);
        if (row.end != EndReason::cancelled) record_run(r, i, row);
      },
      [&](std::size_t finished) {
        if (done && !stop.stop_requested()) done(before + finished);
      });
}

StudyResults run_study(const StudySpec& spec, const BaseScenario& base, unsigned threads,
                       const std::function<void(std::size_t finished)>& done) {
  StudyResults r = unfinished_results(spec);
  run_study(spec, base, threads, r, {}, done);
  return r;
}

void check_resumed_study(const std::filesystem::path& dir, const StudySpec& spec, const BaseScenario& base) {
  const std::filesystem::path resolved = dir / "study.resolved.toml";
  if (file_text(resolved) != resolved_study_toml(spec, base.source)) {
    resume_error(resolved, 0, "differs from the study being resumed",
                 "the directory of an interrupted run of this same study (its study.resolved.toml)");
  }
}

void read_finished_runs(const std::filesystem::path& dir, const StudySpec& spec, const BaseScenario& base,
                        StudyResults& r) {
  check_resumed_study(dir, spec, base);
  read_runs_table(dir / "runs.csv", spec, r);
}

void read_runs_table(const std::filesystem::path& file, const StudySpec& spec, StudyResults& r) {
  std::ifstream in(file, std::ios::binary);
  if (!in) resume_error(file, 0, "cannot be read", "the output directory of an interrupted study (--resume)");
  std::string line;
  std::getline(in, line);
  const std::string header = runs_header(spec);
  if (line != header) resume_error(file, 1, "header '" + line + "'", "'" + header + "'");
  std::vector<unsigned char> from_file(r.size());
  std::size_t last = 0;
  for (int number = 2; std::getline(in, line); ++number) {
    std::size_t run = 0;
    const auto [end, ec] = std::from_chars(line.data(), line.data() + line.size(), run);
    // In run order, as a study writes them: the rows are copied in that order.
    if (ec != std::errc{} || run <= last || run > r.size()) {
      resume_error(file, number, "run number '" + line.substr(0, static_cast<std::size_t>(end - line.data())) + "'",
                   fmt::format("{} to {}, after the row before", last + 1, r.size()));
    }
    last = run;
    const std::string start = row_start(r, run - 1);
    if (!line.starts_with(start))
      resume_error(file, number, "inputs differ from the study's run " + std::to_string(run), start);
    const StudyRow row = parse_row(std::string_view(line).substr(start.size()), r.measures.size(), file, number);
    from_file[run - 1] = 1;
    keep_run(r, run - 1, row);  // its row is copied from `file` (resume_from)
  }
  if (r.table) r.table->resume_from(file, std::move(from_file));
}

std::vector<std::vector<double>> read_number_table(const std::filesystem::path& file, const std::string& header) {
  std::istringstream in(file_text(file));
  std::string line;
  std::getline(in, line);
  if (line != header) resume_error(file, 1, "header '" + line + "'", "'" + header + "'");
  std::vector<std::vector<double>> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<double> row;
    std::istringstream cells(line + ",");  // a last empty cell is read too
    for (std::string cell; std::getline(cells, cell, ',');) {
      double x = std::nan("");
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
      if (!cell.empty() && (ec != std::errc{} || end != cell.data() + cell.size()))
        resume_error(file, number, "cell '" + cell + "'", "a number or an empty cell");
      row.push_back(x);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

void read_runs_lines(const StudySpec& spec, const StudyResults& r, const std::function<void(std::string_view)>& line) {
  if (r.table) return r.table->read_lines(line);
  // A search's runs, every measure in memory.
  line(runs_header(spec));
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r.finished[i]) line(row_text(r, i, r.ends[i], r.row(i)));
  }
}

std::string runs_csv(const StudySpec& spec, const StudyResults& r) {
  std::string out;
  read_runs_lines(spec, r, [&](std::string_view line) { (out += line) += '\n'; });
  return out;
}

std::string statistics_csv(const StudyResults& r) {
  std::string out = "measure,count,mean,standard_deviation,p5,p50,p95,p99\n";
  for (std::size_t k = 0; k < r.kept.size(); ++k) {
    const MeasureStatistics s = measure_statistics(r.column(k));
    out += r.measures[r.kept[k]] + "," + std::to_string(s.count);
    for (const double x : {s.mean, s.standard_deviation, s.p5, s.p50, s.p95, s.p99}) out += "," + number_text(x);
    out += "\n";
  }
  return out;
}

std::string overrun_csv(const StudySpec& spec, const StudyResults& r) {
  std::vector<bool> exceeds;
  for (const double x : r.column(r.kept_index("stopping_distance_m"))) exceeds.push_back(x > *spec.overrun_limit);
  std::string out = "runs,overruns,probability,wilson95_lower,wilson95_upper,overrun_limit_m\n";
  for (const Proportion& p : convergence(exceeds)) {
    out += std::to_string(p.trials) + "," + std::to_string(p.successes) + "," + number_text(p.estimate) + "," +
           number_text(p.lower) + "," + number_text(p.upper) + "," + number_text(*spec.overrun_limit) + "\n";
  }
  return out;
}

std::string sensitivity_csv(const StudySpec& spec, const StudyResults& r) {
  const SensitivityDesign design = sensitivity_design(spec);
  const bool morris = spec.method == SensitivityMethod::morris;
  std::string out = morris ? "measure,key,mu,mu_star,sigma,effects\n" : "measure,key,low,high,base,swing\n";
  for (std::size_t k = 0; k < r.kept.size(); ++k) {
    const std::vector<double> y = r.column(k);
    const std::vector<ElementaryEffects> effects =
        morris ? morris_effects(design, y) : std::vector<ElementaryEffects>{};
    const std::vector<TornadoBar> bars = morris ? std::vector<TornadoBar>{} : tornado(design, y);
    for (std::size_t j = 0; j < spec.variables.size(); ++j) {
      out += r.measures[r.kept[k]] + "," + csv_field(spec.variables[j].key);
      if (morris) {
        const ElementaryEffects& e = effects[j];
        out += "," + number_text(e.mu) + "," + number_text(e.mu_star) + "," + number_text(e.sigma) + "," +
               std::to_string(e.count) + "\n";
      } else {
        const TornadoBar& b = bars[j];
        out += "," + number_text(b.low) + "," + number_text(b.high) + "," + number_text(y[0]) + "," +
               number_text(b.swing()) + "\n";
      }
    }
  }
  return out;
}

void write_study(const std::filesystem::path& dir, bool force, const StudySpec& spec, const BaseScenario& base,
                 const StudyResults& r, const std::string& resume) {
  const auto text = [](std::string s) { return [s = std::move(s)](std::ostream& o) { o << s; }; };
  const auto runs = [&spec, &r](std::ostream& o) {
    read_runs_lines(spec, r, [&](std::string_view line) { o << line << '\n'; });
  };
  std::vector<io::OutputFile> files = {{"runs.csv", runs},
                                       {"study.resolved.toml", text(resolved_study_toml(spec, base.source))}};
  if (!r.complete()) {
    files.push_back(
        {"INCOMPLETE", text(std::to_string(r.finished_count()) + " of " + std::to_string(r.finished.size()) +
                            " runs finished; to run the others:\n" + resume + "\n")});
  } else {
    files.push_back(
        {"runs.h5", {}, [&spec, &r, resolved = resolved_study_toml(spec, base.source)](const std::filesystem::path& p) {
           write_runs_hdf5(spec, r, resolved, p);
         }});
    std::vector<ReportFigure> figures;
    if (spec.kind == StudyKind::compare) {
      // Statistics over all runs would mix the configurations: each has its row.
      const Comparison c = compare_configurations(spec, r);
      files.push_back({"comparison.csv", text(comparison_csv(spec, c))});
      files.push_back({"verdict.txt", text(verdict_text(spec, c))});
      figures = compare_report_figures(spec, c);
      files.push_back({"report.html", text(compare_report_html(spec, c, figures))});
    } else {
      files.push_back({"statistics.csv", text(statistics_csv(r))});
      if (spec.overrun_limit) files.push_back({"overrun.csv", text(overrun_csv(spec, r))});
      if (spec.kind == StudyKind::sensitivity) files.push_back({"sensitivity.csv", text(sensitivity_csv(spec, r))});
      figures = report_figures(spec, r);
      files.push_back({"report.html", text(report_html(spec, r, figures))});
    }
    for (const ReportFigure& f : figures) files.push_back({"figure-" + f.name + ".svg", text(f.svg)});
  }
  io::write_directory(dir, force, files);
}

}  // namespace labrador::studies
