#include "studies/study_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace labrador::studies {

double percentile(std::span<const double> sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

MeasureStatistics measure_statistics(std::span<const double> values) {
  std::vector<double> x;
  for (const double v : values) {
    if (std::isfinite(v)) x.push_back(v);
  }
  MeasureStatistics s;
  s.count = x.size();
  if (x.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.mean = s.standard_deviation = s.p5 = s.p50 = s.p95 = s.p99 = nan;
    return s;
  }
  double sum = 0.0;
  for (const double v : x) sum += v;
  s.mean = sum / static_cast<double>(x.size());
  double squares = 0.0;
  for (const double v : x) squares += (v - s.mean) * (v - s.mean);
  s.standard_deviation = x.size() > 1 ? std::sqrt(squares / static_cast<double>(x.size() - 1)) : 0.0;
  std::sort(x.begin(), x.end());
  s.p5 = percentile(x, 0.05);
  s.p50 = percentile(x, 0.50);
  s.p95 = percentile(x, 0.95);
  s.p99 = percentile(x, 0.99);
  return s;
}

Proportion wilson_interval(std::size_t successes, std::size_t trials, double z) {
  Proportion p;
  p.trials = trials;
  p.successes = successes;
  if (trials == 0) return p;
  const double n = static_cast<double>(trials);
  const double phat = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (phat + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(phat * (1.0 - phat) / n + z2 / (4.0 * n * n));
  p.estimate = phat;
  // Exactly 0 (1) when no run (every run) succeeds, which rounding would miss.
  p.lower = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  p.upper = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return p;
}

std::vector<Proportion> convergence(const std::vector<bool>& exceeds) {
  std::vector<Proportion> out;
  std::size_t successes = 0;
  std::size_t next = 10;
  int step = 0;  // 10, ×2, ×2.5, ×2, ×2, ×2.5, …: 10, 20, 50, 100, 200, 500, …
  for (std::size_t i = 0; i < exceeds.size(); ++i) {
    successes += exceeds[i] ? 1 : 0;
    const std::size_t n = i + 1;
    if (n == next && n != exceeds.size()) {
      out.push_back(wilson_interval(successes, n));
      next = step++ % 3 == 1 ? next / 2 * 5 : next * 2;
    }
  }
  if (!exceeds.empty()) out.push_back(wilson_interval(successes, exceeds.size()));
  return out;
}

}  // namespace labrador::studies
