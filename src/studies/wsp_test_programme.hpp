// studies/wsp_test_programme.hpp — the runs of the WSP test programme
// (studies/wsp_test.hpp, docs/wsp.md §4) and what comes of them.
//
// A plan numbers every run of every case: case i's dry stop once, each
// low-adhesion case `programme.runs` times. A run is a function of its index
// (its scenario edits are drawn from the programme's seed), so the runs can be
// spread over threads or MPI ranks (mpi/wsp_test_mpi.hpp) and give the same
// bits. The first run of each case also keeps its time series, sampled at the
// output interval, for the report's per-case plots (wsp_test_report.hpp).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"
#include "studies/wsp_test.hpp"

namespace labrador::studies {

// One case's representative run at the output interval: per wheelset, SI.
struct WspTestTrace {
  std::vector<double> time;                            // [s]
  std::vector<double> train_speed;                     // ẋ [m/s]
  std::vector<std::vector<double>> wheel_speed;        // θ̇R [m/s]
  std::vector<std::vector<double>> slip;               // creepage s [1]
  std::vector<std::vector<double>> valve;              // 0 apply, 1 hold, 2 dump (the channel's release without valves)
  std::vector<std::vector<double>> cylinder_pressure;  // gauge [Pa]; 0 without valves
};

// What one run gives: its figures and, for a case's first run, its trace.
struct WspTestOutcome {
  WspTestRun run;
  std::optional<WspTestTrace> trace;
};

struct WspTestPlan {
  WspTestSpec spec;
  std::vector<WspTestCase> cases;
  std::size_t wheelsets_per_vehicle = 0;
  std::size_t wheelsets = 0;         // of the train
  bool valves = false;               // valves as fitted (else the paper's on/off release)
  std::vector<std::size_t> case_of;  // per run index
  std::vector<int> run_in_case;      // per run index: 0 for the traced run
};

// The runs of the programme `spec` on the train of `base` (its initial speed
// is the train's maximum).
WspTestPlan plan_wsp_test(const WspTestSpec& spec, const io::LoadedScenario& base);

// The scenario edits of run `index`: the case's, and the trace's outputs on its first run.
std::vector<io::Assignment> wsp_test_run_edits(const WspTestPlan& plan, std::size_t index);

// The outcome of run `index` of the plan once `m` has run to `r`.
WspTestOutcome wsp_test_outcome(const WspTestPlan& plan, std::size_t index, const Model& m, const RunResult& r);

// The base scenario with a run's edits: a file or built-in name as the front end resolves it.
using WspTestLoader = std::function<io::LoadedScenario(const std::vector<io::Assignment>&)>;

// Every run of the plan on `threads` workers, in index order. Every run's
// scenario is compiled first, so that a bad edit fails before any run.
std::vector<WspTestOutcome> run_wsp_test(const WspTestPlan& plan, const WspTestLoader& load, unsigned threads);

// Run `index` alone (an MPI rank's work).
WspTestOutcome run_wsp_test_one(const WspTestPlan& plan, const WspTestLoader& load, std::size_t index);

// The programme judged: every case with its runs, and each case's trace.
struct WspTestResults {
  std::vector<WspTestCaseResult> cases;
  std::vector<WspTestTrace> traces;  // per case
  std::size_t runs = 0;
  std::size_t wheelsets = 0;
  bool valves = false;  // as fitted: valve states and cylinder pressures
  bool passed = true;
};
WspTestResults wsp_test_results(const WspTestPlan& plan, std::vector<WspTestOutcome> outcomes);

// An outcome as doubles and back, bit for bit (MPI's transport).
std::vector<double> pack_outcome(const WspTestOutcome& o);
WspTestOutcome unpack_outcome(std::span<const double> data);

}  // namespace labrador::studies
