// result.hpp — labrador.Result: what a run gives Python.
//
// The recorder keeps its rows in 64 KiB blocks, so a column is strided within
// a block but not contiguous across them. A Result copies the rows once, when
// it is made (on the worker thread, without the GIL), into one row-major
// buffer it owns; every array it hands out is then a read-only view of that
// buffer whose numpy base is the Result, so reading `.timeseries` copies
// nothing and an array keeps its Result alive. It pickles as its fields, the
// samples as bytes, so it crosses processes (multiprocessing, Dask) whole.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"
#include "simulation/summary.hpp"

namespace labrador::python {

struct Result {
  std::string name;  // scenario.name
  std::string source;
  EndReason end = EndReason::standstill;
  double stopping_distance = 0.0;
  nlohmann::json summary;  // summary.json's, less its scenario and source
  std::vector<RunEvent> events;
  std::vector<Column> columns;  // after time, in the order they were recorded
  std::size_t rows = 0;
  std::vector<double> samples;  // rows × (1 + columns.size()), row-major: time, then each column
};

// Runs `s` (without touching Python objects: safe without the GIL).
[[nodiscard]] Result run_scenario(const io::LoadedScenario& s);
// The Result of a run of `s` so far (RunResult::recording set), copied: the
// run may go on.
[[nodiscard]] Result make_result(const io::LoadedScenario& s, const RunResult& run_result);

void bind_result(pybind11::module_& m);

}  // namespace labrador::python
