// scenario_binding.hpp — labrador.Scenario: a scenario read, checked and
// compiled (io::LoadedScenario), and labrador.ScenarioError, raised for bad
// input with the CLI's message and each problem's key path and line.
#pragma once

#include <pybind11/pybind11.h>

namespace labrador::python {

void bind_scenario(pybind11::module_& m);

}  // namespace labrador::python
