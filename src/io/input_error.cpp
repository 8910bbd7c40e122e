#include "io/input_error.hpp"

namespace labrador::io {
namespace {

std::string join(const std::vector<InputProblem>& problems) {
  std::string s;
  for (const InputProblem& p : problems) {
    if (!s.empty()) s.push_back('\n');
    s.append(p.message());
  }
  return s;
}

}  // namespace

// Built with append(): g++ 12 warns falsely (-Wrestrict) on chains of operator+.
std::string InputProblem::message() const {
  std::string s = file;
  if (line > 0) s.append(":").append(std::to_string(line)).append(":").append(std::to_string(column));
  s.append(": ");
  if (!key.empty()) s.append("'").append(key).append("'");
  if (!value.empty()) s.append(" = ").append(value);
  if (!key.empty() || !value.empty()) s.append(": ");
  if (!problem.empty()) s.append(problem).append("; ");
  s.append("expected ").append(expected);
  return s;
}

InputError::InputError(std::vector<InputProblem> problems) : std::runtime_error(join(problems)), problems_(std::move(problems)) {}

}  // namespace labrador::io
