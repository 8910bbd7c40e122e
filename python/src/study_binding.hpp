// study_binding.hpp — labrador.study's compiled half: a study (grid, Monte
// Carlo, or any kind studies::run_study runs) read from a file, the built-in
// library or TOML text, run without the GIL, and its tables as the CSV text
// `labrador study` writes (studies/study_run.hpp), for labrador/__init__.py
// to read into DataFrames.
#pragma once

#include <pybind11/pybind11.h>

namespace labrador::python {

void bind_study(pybind11::module_& m);

}  // namespace labrador::python
