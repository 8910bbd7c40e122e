// tests/support/problems.hpp — the problems reported for input that must fail to load.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "io/input_error.hpp"

namespace labrador::testing {

// The problems `load(text)` throws; a test failure if it loads.
template <class Load>
std::vector<io::InputProblem> problems_of(Load load, const std::string& text) {
  try {
    load(text);
  } catch (const io::InputError& e) {
    EXPECT_FALSE(e.problems().empty());
    return e.problems();
  }
  ADD_FAILURE() << "loaded without error:\n" << text;
  return {};
}

inline const io::InputProblem* find_key(const std::vector<io::InputProblem>& problems, const std::string& key) {
  const auto it =
      std::find_if(problems.begin(), problems.end(), [&](const io::InputProblem& p) { return p.key == key; });
  return it == problems.end() ? nullptr : &*it;
}

}  // namespace labrador::testing
