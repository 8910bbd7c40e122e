// io/param_reference.hpp — `labrador params`: every parameter with its unit,
// default, admissible range (and why), meaning and source, walked from the
// same field list that reads scenarios, so the ranges shown are the ones
// enforced. Array elements are shown once, with "[]" in the path. Each row
// also names the workbench panel it belongs to (`labrador serve`, docs/workbench.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/fields.hpp"

namespace labrador::io {

struct ParamRow {
  std::string path;  // "train.vehicles[].mass"
  std::string kind;  // "quantity", "integer", "flag", "text", "choice", "list"
  std::string unit;  // SI unit ("" when dimensionless)
  std::string default_value;
  std::optional<Bounds> range;  // quantities and whole numbers (SI; whole numbers have no reason)
  std::string meaning;
  std::string source;
  std::vector<std::string> choices;  // the names a "choice" accepts
  // The panel of the paper's GUI (§5) it is set in: train, vehicle, wheelset,
  // wsp, sander, environment or simulation.
  std::string group;
};

std::vector<ParamRow> parameter_reference();
std::string parameter_reference_text();  // aligned plain-text table
std::string parameter_reference_json();  // for the GUI and other tools

}  // namespace labrador::io
