// bench/numbers.hpp — the benchmarks' argument numbers and the median of repeated timings.
#pragma once

#include <algorithm>
#include <charconv>
#include <string_view>
#include <vector>

namespace labrador::benchmarks {

inline bool parse_number(std::string_view text, int& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace labrador::benchmarks
