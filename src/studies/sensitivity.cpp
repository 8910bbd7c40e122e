#include "studies/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "studies/sampling.hpp"

namespace labrador::studies {

SensitivityDesign one_at_a_time_design(const std::vector<double>& base) {
  SensitivityDesign d;
  const std::size_t k = base.size();
  d.trajectory_length = 2 * k + 1;
  d.points.push_back(base);
  d.moved.push_back(0);
  for (std::size_t j = 0; j < k; ++j) {
    for (const double x : {0.0, 1.0}) {
      d.points.push_back(base);
      d.points.back()[j] = x;
      d.moved.push_back(j);
    }
  }
  return d;
}

SensitivityDesign morris_design(std::size_t k, std::size_t r, std::size_t p, std::uint64_t seed) {
  SensitivityDesign d;
  d.trajectory_length = k + 1;
  const double top = static_cast<double>(p - 1);
  const double delta = static_cast<double>(p) / (2.0 * top);
  for (std::size_t t = 0; t < r; ++t) {
    std::vector<double> x(k);
    std::vector<double> order_key(k);
    for (std::size_t j = 0; j < k; ++j) {
      const auto level = std::min(p - 1, static_cast<std::size_t>(uniform01(seed, t, j) * static_cast<double>(p)));
      x[j] = static_cast<double>(level) / top;
      order_key[j] = uniform01(seed, t, k + j);
    }
    std::vector<std::size_t> order(k);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return order_key[a] < order_key[b]; });
    d.points.push_back(x);
    d.moved.push_back(0);
    for (const std::size_t j : order) {
      // Up from the lower half of the levels, down from the upper half.
      x[j] = x[j] + delta <= 1.0 + 1e-12 ? std::min(1.0, x[j] + delta) : std::max(0.0, x[j] - delta);
      d.points.push_back(x);
      d.moved.push_back(j);
    }
  }
  return d;
}

std::vector<ElementaryEffects> morris_effects(const SensitivityDesign& d, const std::vector<double>& y) {
  const std::size_t k = d.trajectory_length - 1;
  std::vector<std::vector<double>> effects(k);
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    if (i % d.trajectory_length == 0) continue;  // a trajectory's start
    const std::size_t j = d.moved[i];
    const double step = d.points[i][j] - d.points[i - 1][j];
    const double ee = (y[i] - y[i - 1]) / step;
    if (std::isfinite(ee)) effects[j].push_back(ee);
  }
  std::vector<ElementaryEffects> out(k);
  for (std::size_t j = 0; j < k; ++j) {
    const std::vector<double>& e = effects[j];
    ElementaryEffects& o = out[j];
    o.count = e.size();
    if (e.empty()) {
      o.mu = o.mu_star = o.sigma = std::nan("");
      continue;
    }
    const double n = static_cast<double>(e.size());
    for (const double x : e) {
      o.mu += x / n;
      o.mu_star += std::abs(x) / n;
    }
    double ss = 0.0;
    for (const double x : e) ss += (x - o.mu) * (x - o.mu);
    o.sigma = e.size() < 2 ? std::nan("") : std::sqrt(ss / (n - 1.0));
  }
  return out;
}

double TornadoBar::swing() const noexcept { return std::abs(high - low); }

std::vector<TornadoBar> tornado(const SensitivityDesign& d, const std::vector<double>& y) {
  const std::size_t k = (d.trajectory_length - 1) / 2;
  std::vector<TornadoBar> out(k);
  for (std::size_t j = 0; j < k; ++j) out[j] = {y[1 + 2 * j], y[2 + 2 * j]};
  return out;
}

}  // namespace labrador::studies
