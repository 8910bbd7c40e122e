// bench/bench_support.hpp — what the benchmarks of a stop share: the scenario a
// CASE argument names (and bench/numbers.hpp).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "io/embedded_files.hpp"
#include "io/scenario_loader.hpp"
#include "numbers.hpp"

namespace labrador::benchmarks {

// A number of cars (the built-in benchmark/stop-<N>car.toml), the name of
// another built-in benchmark scenario ("emu4-4car"), or a scenario file path.
inline io::LoadedScenario load_case(const std::string& c) {
  int cars = 0;
  const std::string builtin = parse_number(c, cars) ? "benchmark/stop-" + c + "car.toml" : "benchmark/" + c + ".toml";
  if (const auto text = io::find_embedded_file(builtin)) return io::load_scenario_text(*text, builtin);
  if (std::filesystem::exists(c)) return io::load_scenario_file(c);
  throw std::invalid_argument("'" + c + "' is neither a built-in " + builtin + " nor a file");
}

}  // namespace labrador::benchmarks
