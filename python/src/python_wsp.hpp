// python_wsp.hpp — a Python callable as the WSP controller of a labrador.Simulation
// (docs/python.md "A WSP controller in Python"), for prototyping what a C
// plug-in would do: it is called through the same ABI
// (labrador/wsp_controller.h, wheelset/wsp_plugin.hpp) with a WspSample of
// the same fields, and returns the valve command, "apply", "hold" or "dump"
// (or 0, 1, 2). Its exception ends the run and is raised again by step()
// or run_until(); so is a C plug-in's failed call, as a RuntimeError.
#pragma once

#include <exception>
#include <memory>

#include <pybind11/pybind11.h>

#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"
#include "wheelset/wsp_plugin.hpp"

namespace labrador::python {

class PythonWspController {
 public:
  explicit PythonWspController(pybind11::object callable);
  PythonWspController(const PythonWspController&) = delete;
  PythonWspController& operator=(const PythonWspController&) = delete;

  // `s` with every vehicle's WSP on and controlled by the callable (none: `s` as it is).
  [[nodiscard]] io::LoadedScenario installed(const io::LoadedScenario& s) const;
  // The callable's exception, or a plug-in's failure that ended `r`, raised in Python.
  void raise_if_failed(const RunResult& r);

  // What the ABI's functions reach it by (python_wsp.cpp).
  pybind11::object callable;
  std::exception_ptr raised;

 private:
  std::shared_ptr<WspPlugin> plugin_;
};

// labrador.WspSample, the argument of the callable.
void bind_wsp_controller(pybind11::module_& m);

}  // namespace labrador::python
