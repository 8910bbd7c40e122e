// wheelset/kalker.cpp — table lookup of Kalker's c11 (docs/sources.md §3.1).
#include "wheelset/kalker.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace labrador {
namespace {

// Kalker's thesis Table E.3, c11 only, rows g = 0.1, 0.2, …, 1.0 and columns
// ν = 0, 0.25, 0.5 (CONTACT `linrol`, docs/sources.md §3.1). Both tables share the
// g = 1 row, so the lookup is continuous at a = b.
using Row = std::array<double, 3>;
constexpr std::array<Row, 10> c11_a_less_b{{
    {2.51, 3.31, 4.85},
    {2.59, 3.37, 4.81},
    {2.68, 3.44, 4.80},
    {2.78, 3.53, 4.82},
    {2.88, 3.62, 4.83},
    {2.98, 3.72, 4.91},
    {3.09, 3.81, 4.97},
    {3.19, 3.91, 5.05},
    {3.29, 4.01, 5.12},
    {3.40, 4.12, 5.20},
}};
constexpr std::array<Row, 10> c11_a_greater_b{{
    {10.7, 11.7, 12.9},
    {6.96, 7.78, 8.82},
    {5.57, 6.34, 7.34},
    {4.84, 5.57, 6.57},
    {4.37, 5.10, 6.11},
    {4.06, 4.78, 5.80},
    {3.82, 4.54, 5.58},
    {3.65, 4.36, 5.42},
    {3.51, 4.22, 5.30},
    {3.40, 4.12, 5.20},
}};

[[noreturn]] void throw_out_of_range(const char* what, double value, const char* range) {
  // Shortest round-trip form: 10.1 reads "10.1", 0.0999999 is not shown as 0.1.
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  throw std::domain_error(std::string("kalker_c11: ") + what + " = " + std::string(buffer, end) + " is outside " +
                          range);
}

}  // namespace

double kalker_c11(double a_over_b, double poisson_ratio) {
  // Negated comparisons so that NaN is rejected too.
  if (!(a_over_b >= 0.1 && a_over_b <= 10.0)) throw_out_of_range("a/b", a_over_b, "[0.1, 10]");
  if (!(poisson_ratio >= 0.0 && poisson_ratio <= 0.5)) {
    throw_out_of_range("Poisson's ratio", poisson_ratio, "[0, 0.5]");
  }

  // g = min(a/b, b/a) ∈ [0.1, 1] selects the table.
  const bool a_less_b = a_over_b <= 1.0;
  const double g = a_less_b ? a_over_b : 1.0 / a_over_b;
  const std::array<Row, 10>& table = a_less_b ? c11_a_less_b : c11_a_greater_b;

  // Linear in g between rows i and i+1 (row i holds g = 0.1·(i+1)). The
  // clamps guard g = 1 (fac = 1 on the last interval) and rounding at 0.1.
  const double t = std::clamp(10.0 * g - 1.0, 0.0, 9.0);
  const double i_low = std::min(std::floor(t), 8.0);
  const double fac = t - i_low;
  const auto i = static_cast<std::size_t>(i_low);
  Row c{};
  for (std::size_t k = 0; k < 3; ++k) c[k] = (1.0 - fac) * table[i][k] + fac * table[i + 1][k];

  // Quadratic Lagrange interpolation of 1/c11 through ν = 0, 0.25, 0.5 (as
  // CONTACT): the basis weights are 1, 0, 0 at the nodes, so nodes are exact.
  const double nu = poisson_ratio;
  const double w0 = (nu - 0.25) * (nu - 0.5) * 8.0;
  const double w1 = -nu * (nu - 0.5) * 16.0;
  const double w2 = nu * (nu - 0.25) * 8.0;
  return 1.0 / (w0 / c[0] + w1 / c[1] + w2 / c[2]);
}

}  // namespace labrador
