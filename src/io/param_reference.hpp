// io/param_reference.hpp — `labrador params`: every parameter with its unit,
// default, admissible range (and why), meaning and source, walked from the
// same field list that reads scenarios, so the ranges shown are the ones
// enforced. Array elements are shown once, with "[]" in the path.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/fields.hpp"

namespace labrador::io {

struct ParamRow {
  std::string path;     // "train.vehicles[].mass"
  std::string kind;     // "quantity", "integer", "flag", "text", "choice", "list"
  std::string unit;     // SI unit ("" when dimensionless)
  std::string default_value;
  std::optional<Bounds> range;  // quantities and whole numbers (SI; whole numbers have no reason)
  std::string meaning;
  std::string source;
};

std::vector<ParamRow> parameter_reference();
std::string parameter_reference_text();   // aligned plain-text table
std::string parameter_reference_json();   // for the GUI and other tools

}  // namespace labrador::io
