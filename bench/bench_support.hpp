// bench/bench_support.hpp — what the benchmarks share: the scenario a CASE
// argument names, and the median of repeated timings.
#pragma once

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/embedded_files.hpp"
#include "io/scenario_loader.hpp"

namespace labrador::benchmarks {

inline bool parse_number(std::string_view text, int& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

// A number of cars (the built-in benchmark/stop-<N>car.toml), the name of
// another built-in benchmark scenario ("emu4-4car"), or a scenario file path.
inline io::LoadedScenario load_case(const std::string& c) {
  int cars = 0;
  const std::string builtin = parse_number(c, cars) ? "benchmark/stop-" + c + "car.toml" : "benchmark/" + c + ".toml";
  if (const auto text = io::find_embedded_file(builtin)) return io::load_scenario_text(*text, builtin);
  if (std::filesystem::exists(c)) return io::load_scenario_file(c);
  throw std::invalid_argument("'" + c + "' is neither a built-in " + builtin + " nor a file");
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace labrador::benchmarks
