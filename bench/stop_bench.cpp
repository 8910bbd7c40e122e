// bench/stop_bench.cpp — whole-stop benchmark: labrador_bench_stop.
//
//   labrador_bench_stop CASE [--repeats N] [--min-time SECONDS] [--no-record]
//
// CASE is a number of cars (the built-in scenarios/benchmark/stop-<N>car.toml),
// the name of another built-in benchmark scenario ("emu4-4car"), or a path to a
// scenario file. The scenario is loaded and compiled once; then `run()` with the
// time series recorded in memory (as `labrador run` records it) is repeated N
// times — by default as often as fits in the minimum time (2 s), at least 5.
// --no-record runs without the time series, to see what recording costs.
// Prints one JSON line:
//   cars, wheelsets, simulated_s          the stop: train length and simulated duration
//   wall_s_per_stop                       median wall-clock time of one run() [s]
//   real_time_factor                      simulated_s / wall_s_per_stop
//   ns_per_wheelset_step                  wall_s_per_stop / (steps × wheelsets) [ns]
//   stops_per_minute_per_core             60 / wall_s_per_stop (one thread)
//   peak_rss_mb                           peak resident set of the process (getrusage) [MiB]
//   page_faults_per_stop                  minor page faults per timed run (first touch of
//                                         fresh memory; costly on some virtual machines)
//   steps, recorded_rows, repeats, record
//   ns_per_polach_evaluation              one Polach force evaluation (eqs. 8–10, the fast
//                                         kernel, scalar) on the case's first wheelset and
//                                         rail condition over a creepage sweep, as
//                                         labrador_bench_micro's BM_PolachCreepForce/fast:1
//                                         times it, median of 5 rounds of 2^22 [ns]
//   wheelset_step_per_polach              ns_per_wheelset_step / ns_per_polach_evaluation:
//                                         the step's cost in force evaluations
// Model loading is not timed: one Model serves every run of a study.
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_support.hpp"
#include "simulation/run.hpp"
#include "studies/batch.hpp"

namespace {

using namespace labrador;
using benchmarks::load_case;
using benchmarks::median;
using benchmarks::parse_number;

constexpr const char* usage =
    "usage: labrador_bench_stop CASE [--repeats N] [--min-time SECONDS] [--no-record]\n"
    "  CASE: number of cars (built-in benchmark/stop-<N>car.toml), a built-in benchmark\n"
    "        scenario name (emu4-4car), or a scenario file path\n";

struct Options {
  std::string scenario_case;
  int repeats = 0;        // 0: as many as fit in min_time
  double min_time = 2.0;  // [s]
  bool record = true;     // keep the time series in memory, as `labrador run` does
};

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--repeats" && has_value) {
      if (!parse_number(argv[++i], o.repeats) || o.repeats < 1)
        throw std::invalid_argument("--repeats: a positive integer");
    } else if (arg == "--min-time" && has_value) {
      o.min_time = std::strtod(argv[++i], nullptr);
      if (!(o.min_time >= 0.0)) throw std::invalid_argument("--min-time: seconds ≥ 0");
    } else if (arg == "--no-record") {
      o.record = false;
    } else if (o.scenario_case.empty() && !arg.starts_with("--")) {
      o.scenario_case = arg;
    } else {
      throw std::invalid_argument("unexpected argument '" + std::string(arg) + "'");
    }
  }
  if (o.scenario_case.empty()) throw std::invalid_argument("no CASE given");
  return o;
}

rusage resource_usage() {
  rusage usage_self{};
  getrusage(RUSAGE_SELF, &usage_self);
  return usage_self;
}

struct TimedRun {
  double wall_s = 0.0;
  RunResult result;
};

TimedRun timed_run(const Model& m, bool record) {
  const auto start = std::chrono::steady_clock::now();
  RunResult r = run(m, RunOptions{record});
  const auto end = std::chrono::steady_clock::now();
  return {std::chrono::duration<double>(end - start).count(), std::move(r)};
}

// One Polach evaluation [ns]: the floor of a wheelset-step, measured in the
// same process as the stop so that the ratio of the two is of one machine state.
double polach_evaluation_ns(const Model& m) {
  const WheelsetModel& wm = m.wheelsets.front();
  const AdhesionCondition& wet = m.adhesion.value(0);
  // Creepages 0 to 0.3 on a quadratic grid, as bench/micro_bench.cpp sweeps them.
  std::array<double, 256> creepage{};
  for (std::size_t i = 0; i < creepage.size(); ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(creepage.size() - 1);
    creepage[i] = 0.3 * f * f;
  }
  const double speed = 30.0;  // [m/s]
  constexpr std::size_t evaluations = std::size_t{1} << 22;
  std::vector<double> rounds;
  for (int round = 0; round < 5; ++round) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < evaluations; ++i) {
      CreepForce f = polach_creep_force(wet, wm.polach, creepage[i % creepage.size()], speed, PolachKernel::fast);
      asm volatile("" : : "r,m"(f.force), "r,m"(f.dforce_dcreepage), "r,m"(f.friction_coefficient) : "memory");
    }
    const auto end = std::chrono::steady_clock::now();
    rounds.push_back(std::chrono::duration<double>(end - start).count() * 1e9 / static_cast<double>(evaluations));
  }
  return median(rounds);
}

int bench(const Options& o) {
  const io::LoadedScenario loaded = load_case(o.scenario_case);
  const Model& m = loaded.model;

  // A first run warms caches and sizes the repeat count; it is not counted.
  TimedRun first = timed_run(m, o.record);
  if (first.result.reason != EndReason::standstill) {
    std::cerr << "labrador_bench_stop: " << loaded.source << " did not end at standstill ("
              << end_reason_name(first.result.reason) << ") " << first.result.failure << "\n";
    return 3;
  }
  const double simulated_s = first.result.final_state.time;
  const std::uint64_t steps = first.result.final_state.step_count;
  const std::size_t rows = first.result.recording ? first.result.recording->rows() : 0;
  first.result = RunResult{};  // release the time series: peak RSS is one run's

  int repeats = o.repeats;
  if (repeats == 0) {
    const double estimate = std::max(first.wall_s, 1e-6);
    repeats = std::clamp(static_cast<int>(std::ceil(o.min_time / estimate)), 5, 100000);
  }
  const long faults_before = resource_usage().ru_minflt;
  std::vector<double> wall;
  wall.reserve(static_cast<std::size_t>(repeats));
  for (int i = 0; i < repeats; ++i) {
    const TimedRun t = timed_run(m, o.record);
    if (t.result.final_state.step_count != steps) {
      std::cerr << "labrador_bench_stop: run " << i + 1 << " differs from the first ("
                << t.result.final_state.step_count << " steps, not " << steps << ")\n";
      return 1;
    }
    wall.push_back(t.wall_s);
  }

  const rusage after = resource_usage();
  const double wall_s = median(wall);
  const double wheelsets = static_cast<double>(m.wheelsets.size());
  nlohmann::ordered_json j;
  j["case"] = o.scenario_case;
  j["cars"] = m.vehicles.size();
  j["wheelsets"] = m.wheelsets.size();
  j["simulated_s"] = simulated_s;
  j["wall_s_per_stop"] = wall_s;
  j["real_time_factor"] = simulated_s / wall_s;
  j["ns_per_wheelset_step"] = wall_s * 1e9 / (static_cast<double>(steps) * wheelsets);
  j["stops_per_minute_per_core"] = 60.0 / wall_s;
  j["peak_rss_mb"] = static_cast<double>(after.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
  j["page_faults_per_stop"] = static_cast<double>(after.ru_minflt - faults_before) / repeats;
  j["steps"] = steps;
  j["recorded_rows"] = rows;
  j["repeats"] = repeats;
  j["record"] = o.record;
  const double polach_ns = polach_evaluation_ns(m);
  j["ns_per_polach_evaluation"] = polach_ns;
  j["wheelset_step_per_polach"] = wall_s * 1e9 / (static_cast<double>(steps) * wheelsets) / polach_ns;
  std::cout << j.dump() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // As `labrador` itself: a process that runs many stops keeps freed memory.
  labrador::studies::keep_freed_memory();
  try {
    return bench(parse_options(argc, argv));
  } catch (const std::invalid_argument& e) {
    std::cerr << "labrador_bench_stop: " << e.what() << "\n" << usage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "labrador_bench_stop: " << e.what() << "\n";
    return 2;
  }
}
