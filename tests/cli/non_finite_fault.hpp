// tests/cli/non_finite_fault.hpp — the fault of labrador-test-non-finite, a
// test build of the CLI (tests/CMakeLists.txt): every scenario it loads has
// its compiled model corrupted as tests/simulation/non_finite_test.cpp does,
// so that its run ends non-finite. A valid scenario cannot do that, and the
// shipped labrador has no such path.
#pragma once

#include <limits>

#include "io/scenario_loader.hpp"
#include "simulation/model.hpp"

namespace labrador::cli_test {

inline void make_non_finite(io::LoadedScenario& loaded) {
  if (loaded.model.wheelsets.empty()) return;
  loaded.model.wheelsets.front().wheel.radius = std::numeric_limits<double>::quiet_NaN();
  loaded.model.wheelset_batches = wheelset_batches(loaded.model);
}

}  // namespace labrador::cli_test
