#include "scenario_binding.hpp"

#include <optional>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "io/embedded_files.hpp"
#include "io/input_error.hpp"
#include "io/scenario_library.hpp"
#include "io/scenario_loader.hpp"

namespace py = pybind11;

namespace labrador::python {
namespace {

py::list problem_list(const io::InputError& e) {
  py::list list;
  for (const io::InputProblem& p : e.problems()) {
    py::dict d;
    d["file"] = p.file;
    d["line"] = p.line;
    d["column"] = p.column;
    d["key"] = p.key;
    d["value"] = p.value;
    d["problem"] = p.problem;
    d["expected"] = p.expected;
    d["message"] = p.message();
    list.append(std::move(d));
  }
  return list;
}

// ScenarioError(ValueError) with `.problems`; its message is InputError's
// what(), the text `labrador run` prints.
void register_scenario_error(py::module_& m) {
  // Released on purpose: the type lives as long as the interpreter, and a
  // static py::object would be destroyed after it (pybind11's documented idiom).
  static const py::handle type = py::exception<io::InputError>(m, "ScenarioError", PyExc_ValueError).release();
  type.attr("__doc__") =
      "A scenario that cannot be read or compiled. str() is the message `labrador run` prints; .problems lists "
      "each problem as a dict: file, line, column (0: unknown), key (dotted path), value, problem, expected, message.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::InputError& e) {
      py::object error = type(e.what());
      error.attr("problems") = problem_list(e);
      PyErr_SetObject(type.ptr(), error.ptr());
    }
  });
}

// The scenario with `simulation.outputs` replaced, compiled again. A bad
// pattern is reported like one written in the file, under its key path.
io::LoadedScenario with_outputs(const io::LoadedScenario& s, std::vector<std::string> outputs) {
  io::LoadedScenario out{s.source, s.scenario, {}, s.warnings};
  out.scenario.simulation.outputs = std::move(outputs);
  try {
    out.model = compile(out.scenario);
  } catch (const ScenarioError& e) {
    std::vector<io::InputProblem> problems;
    for (const ScenarioProblem& found : e.problems()) {
      io::InputProblem p;
      p.file = s.source;
      p.key = found.path;
      p.expected = found.message;
      p.suggestion = found.suggestion;
      problems.push_back(std::move(p));
    }
    throw io::InputError(std::move(problems));
  }
  return out;
}

// A scenario of the built-in library by the name `labrador list` gives it.
io::LoadedScenario load_library(const std::string& name) {
  const io::LibraryEntry* e = io::find_library_entry(name);
  if (e == nullptr || e->kind == io::LibraryKind::preset || e->kind == io::LibraryKind::study) {
    io::InputProblem p;
    p.file = name;
    p.problem = e == nullptr                         ? "no such scenario in the built-in library"
                : e->kind == io::LibraryKind::preset ? "this is a train preset, not a scenario"
                                                     : "this is a study, not a scenario: labrador.study()";
    const auto near = io::closest_library_name(
        name, {io::LibraryKind::scenario, io::LibraryKind::validation, io::LibraryKind::benchmark});
    if (e == nullptr && near) p.suggestion = "'" + *near + "'";
    p.expected = "one of labrador.library()";
    throw io::InputError({p});
  }
  return io::load_scenario_text(e->text, "scenarios/" + std::string(e->path) + " (built in)");
}

// The name now of a library entry called `name` before, or None.
std::optional<std::string> renamed(const std::string& name) {
  const io::LibraryEntry* e = io::find_renamed_library_entry(name);
  return e ? std::optional<std::string>(e->name) : std::nullopt;
}

}  // namespace

void bind_scenario(py::module_& m) {
  register_scenario_error(m);

  py::class_<io::LoadedScenario>(
      m, "Scenario", "A scenario read, checked and compiled; made by labrador.load(), run by labrador.run().")
      .def_readonly("source", &io::LoadedScenario::source, "Where it was read from")
      .def_property_readonly(
          "warnings",
          [](const io::LoadedScenario& s) {
            std::vector<std::string> messages;
            for (const io::InputProblem& w : s.warnings) messages.push_back(w.message());
            return messages;
          },
          "Unusual values, used as given, as `labrador check` prints them (io/scenario_warnings.hpp)")
      .def(
          "resolved_toml", [](const io::LoadedScenario& s) { return io::resolved_scenario_toml(s.scenario, s.source); },
          "Every parameter, presets expanded, in SI units: the scenario.resolved.toml `labrador run` writes")
      .def(
          "resolved_json", [](const io::LoadedScenario& s) { return io::resolved_scenario_json(s.scenario); },
          "The resolved scenario as JSON text (json.loads gives the dict form)")
      .def("__repr__", [](const io::LoadedScenario& s) { return "<labrador.Scenario from " + s.source + ">"; })
      // Pickled as its resolved JSON, which compiles to the same Model (tests/python/test_pickle.py):
      // what a Dask worker or multiprocessing pool receives.
      .def(py::pickle(
          [](const io::LoadedScenario& s) { return py::make_tuple(io::resolved_scenario_json(s.scenario), s.source); },
          [](const py::tuple& t) {
            return io::load_scenario_json(t[0].cast<std::string>(), t[1].cast<std::string>());
          }));

  m.def(
      "load_file", [](const std::filesystem::path& path) { return io::load_scenario_file(path); }, py::arg("path"),
      "A TOML file, or JSON for a name ending in .json");
  m.def(
      "load_text",
      [](std::string_view toml, const std::string& source) { return io::load_scenario_text(toml, source); },
      py::arg("toml"), py::arg("source"), "TOML text");
  m.def("load_json", &io::load_scenario_json, py::arg("json"), py::arg("source"), "JSON text");
  m.def(
      "load_default", [] { return io::load_default_scenario(); }, "The built-in default scenario");
  m.def("load_library", &load_library, py::arg("name"),
        "A scenario of the built-in library by the name labrador list gives, e.g. 't1107-none'");
  m.def("renamed", &renamed, py::arg("name"),
        "The name now of a built-in scenario once called `name` ('library/t1107-none'), or None");
  m.def("with_outputs", &with_outputs, py::arg("scenario"), py::arg("outputs"),
        "The scenario recording the signals `outputs` select instead");
}

}  // namespace labrador::python
