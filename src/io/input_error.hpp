// io/input_error.hpp — bad input, reported the way engineers can act on it:
// file:line:column, the key, the value found and what was expected.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace labrador::io {

struct InputProblem {
  std::string file;
  int line = 0;      // 0: unknown
  int column = 0;
  std::string key;   // dotted path, e.g. "train.vehicles[0].mass"
  std::string value; // as written, or empty
  std::string problem;  // what is wrong, when "expected …" alone does not say it
  std::string expected;

  // One line, of bounded length whatever the input (long values are cut).
  [[nodiscard]] std::string message() const;
};

class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<InputProblem> problems);
  [[nodiscard]] const std::vector<InputProblem>& problems() const noexcept { return problems_; }

 private:
  std::vector<InputProblem> problems_;
};

}  // namespace labrador::io
