// bench/micro_bench.cpp — micro-benchmarks of the hot loop (Google Benchmark).
//
//   BM_PolachCreepForce   one evaluation of eqs. (8)–(10) with the wheelset's load-fixed factors
//                         (as the wheel solver makes it), creepage swept over 0 … 0.3
//   BM_WheelsetStep       one §2.4 wheelset step of a compiled Class 158 wheelset on
//                         μ0 = 0.05, the brake applied and released as a WSP would
//   BM_WheelsetLanes      the same for four such wheelsets side by side (AVX2), each a
//                         quarter of the cycle apart; items = wheelset-steps
//   BM_WheelsetLanesAlongTheStop  the same kernel on the lanes of the 4-car benchmark
//                         stop, batch after batch as its steps fill them (slides, WSP
//                         releases, second Newton evaluations); items = wheelset-steps
//   BM_TrainStep/N        one step() of the N-car benchmark stop (scenarios/benchmark/),
//                         averaged over whole stops; items = wheelset-steps
//
// Run with scripts/bench.sh, or directly: labrador_bench_micro --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/embedded_files.hpp"
#include "io/scenario_loader.hpp"
#include "simulation/step.hpp"
#include "wheelset/contact_patch.hpp"
#include "wheelset/lanes.hpp"
#include "wheelset/wheelset.hpp"

namespace labrador {
namespace {

// The whole-stop benchmark scenario with `cars` cars, from the built-in library.
io::LoadedScenario load_stop_scenario(int cars) {
  const std::string name = "benchmark/stop-" + std::to_string(cars) + "car.toml";
  const auto text = io::find_embedded_file(name);
  if (!text) throw std::runtime_error("no built-in scenario " + name);
  return io::load_scenario_text(*text, name);
}

// Creepages from 0 to 0.3 on a quadratic grid: dense in the creep region, where a
// run spends most evaluations, and reaching well into full slide.
std::array<double, 256> creepage_sweep() {
  std::array<double, 256> s{};
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(s.size() - 1);
    s[i] = 0.3 * f * f;
  }
  return s;
}

// Arg 1: the fast kernel the wheel solver uses; 0: the reference (C library exp, atan).
void BM_PolachCreepForce(benchmark::State& state) {
  const PolachKernel kernel = state.range(0) != 0 ? PolachKernel::fast : PolachKernel::reference;
  const io::LoadedScenario loaded = load_stop_scenario(2);
  const WheelsetModel& wm = loaded.model.wheelsets.front();
  const AdhesionCondition& wet = loaded.model.adhesion.value(0);
  const std::array<double, 256> creepage = creepage_sweep();
  const double speed = 30.0;  // [m/s]
  std::size_t i = 0;
  for (auto _ : state) {
    CreepForce f = polach_creep_force(wet, wm.polach, creepage[i], speed, kernel);  // as the wheel solver calls it
    benchmark::DoNotOptimize(f);
    i = (i + 1) % creepage.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PolachCreepForce)->ArgName("fast")->Arg(0)->Arg(1);

void BM_WheelsetStep(benchmark::State& state) {
  const io::LoadedScenario loaded = load_stop_scenario(2);
  const Model& m = loaded.model;
  const WheelsetModel& wm = m.wheelsets.front();
  const AdhesionCondition& wet = m.adhesion.value(0);
  const double speed = 30.0;  // train speed V, held [m/s]
  // Emergency brake (12 %g) on the vehicle's mass, shared by its four wheelsets,
  // as a torque at the wheel: about twice what μ0 = 0.05 can transmit.
  const VehicleModel& vm = m.vehicles.front();
  const double apply_torque = 0.12 * 9.80665 * vm.mass / static_cast<double>(vm.wheelset_count) * wm.wheel.radius;
  // Applied for 1 s, released for 0.5 s — the cycle of a WSP on low adhesion,
  // so the solver sees creep, slide, lock-up and recovery rather than one
  // converged steady state.
  const auto apply_steps = static_cast<std::size_t>(std::llround(1.0 / m.time_step));
  const auto cycle_steps = static_cast<std::size_t>(std::llround(1.5 / m.time_step));

  WheelsetState s;
  s.angular_speed = speed / wm.wheel.radius;
  std::size_t k = 0;
  for (auto _ : state) {
    const WheelsetInputs in{speed, k < apply_steps ? apply_torque : 0.0, 0.0, &wet, 1.0};
    WheelsetOutputs out = wheelset_step(wm, in, m.time_step, s);
    benchmark::DoNotOptimize(out);
    k = k + 1 == cycle_steps ? 0 : k + 1;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WheelsetStep);

// The same four times over, side by side in lanes (wheelset/lanes.hpp), each
// lane a quarter of the WSP cycle behind the one before; items = wheelset-steps.
__attribute__((target("avx2"))) void wheelset_lanes_loop(benchmark::State& state) {
  const io::LoadedScenario loaded = load_stop_scenario(2);
  const Model& m = loaded.model;
  const WheelsetModel& wm = m.wheelsets.front();
  const AdhesionCondition& wet = m.adhesion.value(0);
  const double speed = 30.0;
  const VehicleModel& vm = m.vehicles.front();
  const double apply_torque = 0.12 * 9.80665 * vm.mass / static_cast<double>(vm.wheelset_count) * wm.wheel.radius;
  const auto apply_steps = static_cast<std::size_t>(std::llround(1.0 / m.time_step));
  const auto cycle_steps = static_cast<std::size_t>(std::llround(1.5 / m.time_step));

  constexpr std::size_t W = lanes::lane_width;
  WheelsetLanes<lanes::Lanes> batch;
  WheelsetState start;
  start.angular_speed = speed / wm.wheel.radius;
  const WheelsetInputs released{speed, 0.0, 0.0, &wet, 1.0};
  const WheelsetLanes<double> one = wheelset_lanes(wm, released, start);
  zip_fields(batch, one, [](lanes::Lanes& lane, double x) { lane = lanes::broadcast<lanes::Lanes>(x); });
  std::array<std::size_t, W> k{};
  for (std::size_t i = 0; i < W; ++i) k[i] = i * cycle_steps / W;
  for (auto _ : state) {
    for (std::size_t i = 0; i < W; ++i) {
      batch.friction_torque_demand[i] = k[i] < apply_steps ? apply_torque : 0.0;
      k[i] = k[i] + 1 == cycle_steps ? 0 : k[i] + 1;
    }
    const BasicWheelsetOutputs<lanes::Lanes> out =
        wheelset_step(batch, m.polach_kernel, m.time_step, m.creepage_tolerance);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(W));
}

void BM_WheelsetLanes(benchmark::State& state) {
  if (!__builtin_cpu_supports("avx2")) {
    state.SkipWithError("this processor has no AVX2: runs step one wheelset at a time");
    return;
  }
  wheelset_lanes_loop(state);
}
BENCHMARK(BM_WheelsetLanes);

// One batch of the kernel's lanes, field by field (zip_fields), lane by lane.
using LaneFields = std::array<double, wheelset_lane_field_count * lanes::lane_width>;

// The lanes each step of the 4-car benchmark stop gives the kernel, batch by
// batch: rebuilt from what the step reads (the wheelsets' state and dead-time
// slots before it, the train speed) and what it finds on the way (rail
// condition, demands, loads, the WSP's release), as simulation/step.cpp
// builds them; checked against the step's own result, lane by lane, so that
// the benchmark cannot drift from what a run computes.
__attribute__((target("avx2"))) std::vector<LaneFields> stop_lanes(const Model& m) {
  constexpr std::size_t W = lanes::lane_width;
  const std::size_t n = m.wheelsets.size();
  State s = initial_state(m);
  StepOutputs out = make_step_outputs(m);
  std::vector<LaneFields> batches;
  std::vector<WheelsetState> before;
  std::vector<double> slot(n);  // what each dead-time ring gives this step: the demand of `delay_length` steps ago
  for (StepStatus status = StepStatus::running; status == StepStatus::running;) {
    before = s.wheelsets;
    for (std::size_t j = 0; j < n; ++j) {
      const WheelsetModel& wm = m.wheelsets[j];
      if (wm.delay_length > 0) slot[j] = s.delay_line[wm.delay_begin + before[j].delay_slot];
    }
    const double speed = s.speed;
    status = step(m, s, out).status;
    for (std::size_t first = 0; first < n; first += W) {
      WheelsetLanes<lanes::Lanes> batch;
      for (std::size_t i = 0; i < W; ++i) {
        const std::size_t j = std::min(first + i, n - 1);
        const WheelsetModel& wm = m.wheelsets[j];
        const double R = wm.wheel.radius;
        const double demand = wm.delay_length == 0 ? out.friction_force_demand[j] * R : slot[j];
        AdhesionCondition adhesion = m.adhesion.value(out.adhesion_segment[j]);
        adhesion.mu0 = out.adhesion_in[j];
        const WheelsetInputs in{speed, s.wsp[wm.wsp_channel].releasing ? 0.0 : demand, out.dynamic_force_demand[j] * R,
                                &adhesion, out.wheel_load[j] / (2.0 * wm.wheel_load)};
        const WheelsetLanes<double> one = wheelset_lanes(wm, in, before[j]);
        zip_fields(batch, one, [i](lanes::Lanes& lane, double x) { lane[i] = x; });
      }
      LaneFields& fields = batches.emplace_back();
      double* f = fields.data();
      zip_fields(batch, batch, [&f](lanes::Lanes& lane, lanes::Lanes&) {
        std::memcpy(f, &lane, sizeof lane);
        f += W;
      });
      const BasicWheelsetOutputs<lanes::Lanes> results =
          wheelset_step(batch, m.polach_kernel, m.time_step, m.creepage_tolerance);
      for (std::size_t i = 0; first + i < std::min(first + W, n); ++i) {
        const WheelsetState& after = s.wheelsets[first + i];
        if (batch.angular_speed[i] != after.angular_speed || batch.friction_torque[i] != after.friction_torque ||
            results.wheel_rail_force[i] != after.wheel_rail_force) {
          throw std::logic_error("the lanes rebuilt for wheelset " + std::to_string(first + i + 1) +
                                 " do not step as the stop did: bench/micro_bench.cpp has drifted from step.cpp");
        }
      }
    }
  }
  return batches;
}

__attribute__((target("avx2"))) void wheelset_lanes_along_the_stop(benchmark::State& state,
                                                                   const std::vector<LaneFields>& batches,
                                                                   const Model& m) {
  constexpr std::size_t W = lanes::lane_width;
  std::size_t k = 0;
  for (auto _ : state) {
    WheelsetLanes<lanes::Lanes> batch;
    const double* f = batches[k].data();
    zip_fields(batch, batch, [&f](lanes::Lanes& lane, lanes::Lanes&) {
      lane = lanes::load(f);
      f += W;
    });
    const BasicWheelsetOutputs<lanes::Lanes> out =
        wheelset_step(batch, m.polach_kernel, m.time_step, m.creepage_tolerance);
    benchmark::DoNotOptimize(out);
    k = k + 1 == batches.size() ? 0 : k + 1;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(W));
}

void BM_WheelsetLanesAlongTheStop(benchmark::State& state) {
  if (!__builtin_cpu_supports("avx2")) {
    state.SkipWithError("this processor has no AVX2: runs step one wheelset at a time");
    return;
  }
  const io::LoadedScenario loaded = load_stop_scenario(4);
  try {
    static const std::vector<LaneFields> batches = stop_lanes(loaded.model);
    wheelset_lanes_along_the_stop(state, batches, loaded.model);
  } catch (const std::logic_error& e) {
    state.SkipWithError(e.what());
  }
}
BENCHMARK(BM_WheelsetLanesAlongTheStop);

void BM_TrainStep(benchmark::State& state) {
  const io::LoadedScenario loaded = load_stop_scenario(static_cast<int>(state.range(0)));
  const Model& m = loaded.model;
  const State start = initial_state(m);
  State s = start;
  StepOutputs out = make_step_outputs(m);
  // Timed here as well, for a counter in plain nanoseconds (the library's
  // inverted rate counters print a misleading unit); the loop's own overhead
  // is a few cycles against some hundred nanoseconds per step.
  const auto start_time = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const StepResult r = step(m, s, out);
    benchmark::DoNotOptimize(r);
    // A new stop from the start: copy-assigning into vectors of the same size
    // allocates nothing, and happens once in some 18,000 steps.
    if (r.status != StepStatus::running) s = start;
  }
  const std::chrono::duration<double, std::nano> elapsed = std::chrono::steady_clock::now() - start_time;
  const auto wheelset_steps = state.iterations() * static_cast<benchmark::IterationCount>(m.wheelsets.size());
  state.SetItemsProcessed(wheelset_steps);
  state.counters["wheelsets"] = static_cast<double>(m.wheelsets.size());
  state.counters["ns_per_wheelset_step"] = elapsed.count() / static_cast<double>(wheelset_steps);
}
BENCHMARK(BM_TrainStep)->ArgName("cars")->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Arg(12);

}  // namespace
}  // namespace labrador

BENCHMARK_MAIN();
