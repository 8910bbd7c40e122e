// module.cpp — labrador._labrador, the compiled half of the Python package;
// labrador/__init__.py is the API over it (docs/python.md).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "io/embedded_files.hpp"
#include "io/param_reference.hpp"
#include "io/scenario_loader.hpp"
#include "result.hpp"
#include "scenario_binding.hpp"
#include "studies/batch.hpp"

namespace py = pybind11;

namespace labrador::python {
namespace {

constexpr std::string_view preset_dir = "presets/";
constexpr std::string_view study_dir = "studies/";  // study files, not scenarios (docs/studies.md)
constexpr std::string_view toml_suffix = ".toml";

// The embedded scenarios a user can run, named by their path under
// scenarios/ without ".toml"; presets are listed by presets(), and study
// files are not scenarios.
std::vector<std::string> library_names() {
  std::vector<std::string> names;
  for (const io::EmbeddedFile& f : io::embedded_files()) {
    if (f.path.starts_with(preset_dir) || f.path.starts_with(study_dir) || !f.path.ends_with(toml_suffix)) continue;
    names.emplace_back(f.path.substr(0, f.path.size() - toml_suffix.size()));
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
  m.def("run", &python::run_one, py::arg("scenario"), "Runs a Scenario to its end, without the GIL");
  m.def("run_many", &python::run_many, py::arg("scenarios"), py::arg("threads") = 0,
        "Runs Scenarios on `threads` workers (0: every core), without the GIL; results in input order");
  m.def("parameter_reference_json", &io::parameter_reference_json, "`labrador params --json`");
  m.def("presets", &io::preset_names, "The train presets a scenario can name");
  m.def("library", &python::library_names, "The built-in scenarios, e.g. 'library/t1107-none'");
}
