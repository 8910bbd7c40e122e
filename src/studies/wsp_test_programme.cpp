#include "studies/wsp_test_programme.hpp"

#include "simulation/summary.hpp"
#include "studies/batch.hpp"

namespace labrador::studies {
namespace {

// The per-wheelset signals of a trace, and the field each fills.
struct TraceSignal {
  const char* name;
  std::vector<std::vector<double>> WspTestTrace::*field;
};
constexpr TraceSignal wheel_signals[] = {{"creepage", &WspTestTrace::slip},
                                         {"cylinder_pressure", &WspTestTrace::cylinder_pressure}};

// The valve command with valves as fitted, else the channel's on/off release.
const char* valve_signal(const WspTestPlan& p) { return p.valves ? "wsp_valve" : "wsp_status"; }

std::vector<double> column(const Recorder& rec, const std::string& name, double scale = 1.0) {
  std::vector<double> v(rec.rows(), 0.0);
  const std::optional<std::size_t> c = rec.find_column(name);
  if (!c) return v;
  for (std::size_t r = 0; r < rec.rows(); ++r) v[r] = rec.value(r, *c) * scale;
  return v;
}

WspTestTrace trace_of(const WspTestPlan& p, const Model& m, const Recorder& rec) {
  WspTestTrace t;
  for (std::size_t r = 0; r < rec.rows(); ++r) t.time.push_back(rec.time(r));
  t.train_speed = column(rec, "speed");
  for (std::size_t j = 0; j < m.wheelsets.size(); ++j) {
    const std::string ws = "ws" + std::to_string(j + 1) + ".";
    t.wheel_speed.push_back(column(rec, ws + "angular_speed", m.wheelsets[j].wheel.radius));
    for (const TraceSignal& s : wheel_signals) (t.*s.field).push_back(column(rec, ws + s.name));
    t.valve.push_back(column(rec, ws + valve_signal(p)));
  }
  return t;
}

// Writes a vector's length and its values; reads them back.
void put(std::vector<double>& out, const std::vector<double>& v) {
  out.push_back(static_cast<double>(v.size()));
  out.insert(out.end(), v.begin(), v.end());
}
std::vector<double> take(std::span<const double>& in) {
  const auto n = static_cast<std::size_t>(in.front());
  std::vector<double> v(in.begin() + 1, in.begin() + 1 + static_cast<std::ptrdiff_t>(n));
  in = in.subspan(1 + n);
  return v;
}
double take_one(std::span<const double>& in) {
  const double x = in.front();
  in = in.subspan(1);
  return x;
}

// The scalar and per-wheelset fields of a run, in their order on the wire.
constexpr double WspTestRun::*run_numbers[] = {&WspTestRun::stopping_distance,
                                               &WspTestRun::adhesion_utilisation,
                                               &WspTestRun::longest_lock,
                                               &WspTestRun::max_slip,
                                               &WspTestRun::longest_release,
                                               &WspTestRun::air_used,
                                               &WspTestRun::lowest_reservoir_pressure};
constexpr std::vector<double> WspTestRun::*run_lists[] = {&WspTestRun::slide_time, &WspTestRun::slide_distance,
                                                          &WspTestRun::slide_energy, &WspTestRun::austenitising_time};
constexpr std::vector<std::vector<double>> WspTestTrace::*trace_lists[] = {
    &WspTestTrace::wheel_speed, &WspTestTrace::slip, &WspTestTrace::valve, &WspTestTrace::cylinder_pressure};

}  // namespace

WspTestPlan plan_wsp_test(const WspTestSpec& spec, const io::LoadedScenario& base) {
  WspTestPlan p;
  p.spec = spec;
  p.cases = wsp_test_cases(spec.programme, base.model.initial_speed);
  p.wheelsets_per_vehicle = base.model.vehicles.front().wheelset_count;
  p.wheelsets = base.model.wheelsets.size();
  p.valves = base.model.vehicles.front().wsp.valves.enabled;
  for (std::size_t i = 0; i < p.cases.size(); ++i) {
    const int runs = p.cases[i].adhesion == WspTestAdhesion::dry ? 1 : spec.programme.runs;
    for (int k = 0; k < runs; ++k) {
      p.case_of.push_back(i);
      p.run_in_case.push_back(k);
    }
  }
  return p;
}

std::vector<io::Assignment> wsp_test_run_edits(const WspTestPlan& plan, std::size_t index) {
  const int k = plan.run_in_case[index];
  std::vector<io::Assignment> edits =
      wsp_test_edits(plan.spec.programme, plan.cases[plan.case_of[index]], k, plan.wheelsets_per_vehicle);
  if (k != 0) return edits;
  // The traced run: what adhesion utilisation needs and what the report plots.
  std::string outputs =
      "[\"speed\", \"position\", \"wheel_rail_force\", \"adhesion\", \"wheel_load\", \"angular_speed\", "
      "\"" +
      std::string(valve_signal(plan)) + "\"";
  for (const TraceSignal& s : wheel_signals) outputs += ", \"" + std::string(s.name) + "\"";
  edits.push_back(io::parse_assignment("simulation.outputs=" + outputs + "]", "wsp-test simulation.outputs"));
  return edits;
}

WspTestOutcome wsp_test_outcome(const WspTestPlan& plan, std::size_t index, const Model& m, const RunResult& r) {
  WspTestOutcome o{wsp_test_run(summarise(m, r)), std::nullopt};
  if (plan.run_in_case[index] == 0 && r.recording) o.trace = trace_of(plan, m, *r.recording);
  return o;
}

std::vector<WspTestOutcome> run_wsp_test(const WspTestPlan& plan, const WspTestLoader& load, unsigned threads) {
  std::vector<io::LoadedScenario> loaded;
  loaded.reserve(plan.case_of.size());
  for (std::size_t i = 0; i < plan.case_of.size(); ++i) loaded.push_back(load(wsp_test_run_edits(plan, i)));
  std::vector<WspTestOutcome> outcomes(loaded.size());
  parallel_for(loaded.size(), threads, [&](std::size_t i) {
    // The time series is read into the outcome and freed with the run.
    outcomes[i] = wsp_test_outcome(plan, i, loaded[i].model, run(loaded[i].model));
  });
  return outcomes;
}

WspTestOutcome run_wsp_test_one(const WspTestPlan& plan, const WspTestLoader& load, std::size_t index) {
  const io::LoadedScenario loaded = load(wsp_test_run_edits(plan, index));
  return wsp_test_outcome(plan, index, loaded.model, run(loaded.model));
}

WspTestResults wsp_test_results(const WspTestPlan& plan, std::vector<WspTestOutcome> outcomes) {
  WspTestResults r;
  r.runs = outcomes.size();
  r.wheelsets = plan.wheelsets;
  r.valves = plan.valves;
  r.traces.resize(plan.cases.size());
  std::vector<std::vector<WspTestRun>> runs(plan.cases.size());
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    const std::size_t c = plan.case_of[k];
    if (outcomes[k].trace) r.traces[c] = std::move(*outcomes[k].trace);
    runs[c].push_back(std::move(outcomes[k].run));
  }
  r.cases = wsp_test_results(plan.spec.criteria, plan.cases, std::move(runs));
  for (const WspTestCaseResult& c : r.cases) r.passed = r.passed && c.passed;
  return r;
}

std::vector<double> pack_outcome(const WspTestOutcome& o) {
  std::vector<double> out = {o.run.valid ? 1.0 : 0.0, static_cast<double>(o.run.safety_trips)};
  for (const auto f : run_numbers) out.push_back(o.run.*f);
  for (const auto f : run_lists) put(out, o.run.*f);
  out.push_back(o.trace ? 1.0 : 0.0);
  if (!o.trace) return out;
  const WspTestTrace& t = *o.trace;
  put(out, t.time);
  put(out, t.train_speed);
  out.push_back(static_cast<double>(t.wheel_speed.size()));
  for (const auto f : trace_lists) {
    for (const std::vector<double>& v : t.*f) put(out, v);
  }
  return out;
}

WspTestOutcome unpack_outcome(std::span<const double> in) {
  WspTestOutcome o;
  o.run.valid = take_one(in) != 0.0;
  o.run.safety_trips = static_cast<int>(take_one(in));
  for (const auto f : run_numbers) o.run.*f = take_one(in);
  for (const auto f : run_lists) o.run.*f = take(in);
  if (take_one(in) == 0.0) return o;
  WspTestTrace t;
  t.time = take(in);
  t.train_speed = take(in);
  const auto wheelsets = static_cast<std::size_t>(take_one(in));
  for (const auto f : trace_lists) {
    for (std::size_t j = 0; j < wheelsets; ++j) (t.*f).push_back(take(in));
  }
  o.trace = std::move(t);
  return o;
}

}  // namespace labrador::studies
