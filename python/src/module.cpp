// module.cpp — labrador._labrador, the compiled half of the Python package;
// labrador/__init__.py is the API over it (docs/python.md).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "io/param_reference.hpp"
#include "io/scenario_library.hpp"
#include "io/scenario_loader.hpp"
#include "plugin_host/wsp_plugin_host.hpp"
#include "python_wsp.hpp"
#include "result.hpp"
#include "scenario_binding.hpp"
#include "simulation_binding.hpp"
#include "study_binding.hpp"
#include "studies/batch.hpp"

namespace py = pybind11;

namespace labrador::python {
namespace {

// The embedded scenarios a user can run, by the names `labrador list` and
// the workbench give them; presets are listed by presets(), and study files
// are not scenarios (io/scenario_library classifies them).
std::vector<std::string> library_names() {
  std::vector<std::string> names;
  for (const io::LibraryEntry& e : io::library_entries()) {
    if (e.kind != io::LibraryKind::preset && e.kind != io::LibraryKind::study) names.push_back(e.name);
  }
  return names;
}

Result run_one(const io::LoadedScenario& s) {
  const py::gil_scoped_release no_gil;
  return run_scenario(s);
}

// Runs share nothing mutable, so the results equal those of run_one in turn.
std::vector<Result> run_many(const std::vector<const io::LoadedScenario*>& scenarios, unsigned threads) {
  std::vector<Result> results(scenarios.size());
  const py::gil_scoped_release no_gil;
  studies::parallel_for(scenarios.size(), threads == 0 ? studies::default_threads() : threads,
                        [&](std::size_t i) { results[i] = run_scenario(*scenarios[i]); });
  return results;
}

}  // namespace
}  // namespace labrador::python

PYBIND11_MODULE(_labrador, m) {
  using namespace labrador;
  m.doc() = "labrador's compiled core; use the labrador package (docs/python.md)";
  python::bind_scenario(m);
  python::bind_result(m);
  python::bind_simulation(m);
  python::bind_wsp_controller(m);
  // Scenarios with wsp.controller = "plugin" load their C plug-in here too; a
  // failed call ends the run and raises (python_wsp.hpp), with no guard
  // against a crash or a call that never returns (labrador-study has one).
  set_wsp_plugin_loader(&plugin_host::load_wsp_plugin_library);
  python::bind_study(m);
  m.def("run", &python::run_one, py::arg("scenario"), "Runs a Scenario to its end, without the GIL");
  m.def("run_many", &python::run_many, py::arg("scenarios"), py::arg("threads") = 0,
        "Runs Scenarios on `threads` workers (0: every core), without the GIL; results in input order");
  m.def("parameter_reference_json", &io::parameter_reference_json, "`labrador params --json`");
  m.def("presets", &io::preset_names, "The train presets a scenario can name");
  m.def("library", &python::library_names, "The built-in scenarios, as labrador list names them, e.g. 't1107-none'");
}
