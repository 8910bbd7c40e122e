// json_to_python.hpp — a JSON value as the Python object json.loads would give.
//
// RunSummary reaches Python through io::summary_json, the walk of its field
// list that writes summary.json, so Python sees the same keys, 1-based
// indices and optional fields as the file — and the same doubles, with no
// text in between.
#pragma once

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace labrador::python {

[[nodiscard]] pybind11::object to_python(const nlohmann::json& j);

}  // namespace labrador::python
