// simulation_binding.hpp — labrador.Simulation's compiled half: a run stepped
// from Python (simulation/simulation.hpp), its state and outputs as live
// read-only numpy views, and the external inputs a controller in Python sets
// between steps (simulation/external_inputs.hpp). docs/python.md "Step by step".
#pragma once

#include <pybind11/pybind11.h>

namespace labrador::python {

void bind_simulation(pybind11::module_& m);

}  // namespace labrador::python
