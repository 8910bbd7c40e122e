#include "studies/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace labrador::studies {
namespace {

std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t hash3(std::uint64_t seed, std::uint64_t run, std::uint64_t variable) noexcept {
  return splitmix64(splitmix64(splitmix64(seed) ^ run) ^ variable);
}

// The run index used for a variable's Latin hypercube permutation, apart
// from every real run.
constexpr std::uint64_t permutation_stream = ~std::uint64_t{0};

}  // namespace

double uniform01(std::uint64_t seed, std::uint64_t run, std::uint64_t variable) noexcept {
  // The top 53 bits, offset by half a step: never 0 or 1.
  return (static_cast<double>(hash3(seed, run, variable) >> 11) + 0.5) * 0x1.0p-53;
}

double normal_quantile(double u) {
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01, -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  constexpr double low = 0.02425;
  double x = 0.0;
  if (u < low) {
    const double q = std::sqrt(-2.0 * std::log(u));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (u <= 1.0 - low) {
    const double q = u - 0.5;
    const double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log(1.0 - u));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  // One Halley step on Φ(x) − u, Φ from erfc.
  const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - u;
  const double step = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(x * x / 2.0);
  return x - step / (1.0 + x * step / 2.0);
}

double inverse_cdf(const Distribution& d, double u) {
  switch (d.kind) {
    case DistributionKind::uniform:
      return d.a + u * (d.b - d.a);
    case DistributionKind::normal:
      return d.a + d.b * normal_quantile(u);
    case DistributionKind::lognormal:
      return d.a * std::exp(d.b * normal_quantile(u));
    case DistributionKind::triangular: {
      const double lo = d.a, mode = d.b, hi = d.c;
      const double f = (mode - lo) / (hi - lo);
      return u < f ? lo + std::sqrt(u * (hi - lo) * (mode - lo)) : hi - std::sqrt((1.0 - u) * (hi - lo) * (hi - mode));
    }
    case DistributionKind::choice: {
      const double total = std::accumulate(d.weights.begin(), d.weights.end(), 0.0);
      double cumulative = 0.0;
      for (std::size_t i = 0; i < d.weights.size(); ++i) {
        cumulative += d.weights[i];
        if (u * total < cumulative) return static_cast<double>(i);
      }
      return static_cast<double>(d.weights.size() - 1);
    }
  }
  return 0.0;
}

std::vector<double> uniforms(std::uint64_t seed, std::uint64_t variable, std::size_t runs, bool latin_hypercube) {
  std::vector<double> u(runs);
  for (std::size_t i = 0; i < runs; ++i) u[i] = uniform01(seed, i, variable);
  if (!latin_hypercube) return u;
  // Fisher–Yates with the variable's own stream of uniforms.
  std::vector<std::size_t> strata(runs);
  std::iota(strata.begin(), strata.end(), std::size_t{0});
  for (std::size_t i = runs; i > 1; --i) {
    const double r = uniform01(seed ^ permutation_stream, i, variable);
    std::swap(strata[i - 1], strata[std::min(i - 1, static_cast<std::size_t>(r * static_cast<double>(i)))]);
  }
  for (std::size_t i = 0; i < runs; ++i) u[i] = (static_cast<double>(strata[i]) + u[i]) / static_cast<double>(runs);
  return u;
}

std::vector<double> sample(const Distribution& d, std::uint64_t seed, std::uint64_t variable, std::size_t runs,
                           bool latin_hypercube) {
  std::vector<double> x = uniforms(seed, variable, runs, latin_hypercube);
  for (double& v : x) v = std::clamp(inverse_cdf(d, v), d.min, d.max);
  return x;
}

}  // namespace labrador::studies
