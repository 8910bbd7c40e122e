// Morris elementary effects and the one-at-a-time tornado on functions with
// known answers (studies/sensitivity.hpp).
#include "studies/sensitivity.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace labrador::studies {
namespace {

std::vector<double> evaluate(const SensitivityDesign& d, const std::function<double(const std::vector<double>&)>& f) {
  std::vector<double> y;
  for (const std::vector<double>& x : d.points) y.push_back(f(x));
  return y;
}

TEST(Morris, TrajectoriesStepOneVariableByDeltaOnTheGrid) {
  const std::size_t k = 4, r = 6, p = 4;
  const SensitivityDesign d = morris_design(k, r, p, 11);
  ASSERT_EQ(d.points.size(), r * (k + 1));
  const double delta = 4.0 / 6.0;
  for (std::size_t t = 0; t < r; ++t) {
    std::vector<int> moved(k, 0);
    for (std::size_t m = 1; m <= k; ++m) {
      const std::size_t i = t * (k + 1) + m;
      for (std::size_t j = 0; j < k; ++j) {
        const double x = d.points[i][j];
        EXPECT_GE(x, 0.0);
        EXPECT_LE(x, 1.0);
        EXPECT_NEAR(x * 3.0, std::round(x * 3.0), 1e-12) << "off the grid of 4 levels";
        const double change = std::abs(x - d.points[i - 1][j]);
        if (j == d.moved[i]) {
          EXPECT_NEAR(change, delta, 1e-12);
        } else {
          EXPECT_EQ(change, 0.0);
        }
      }
      ++moved[d.moved[i]];
    }
    EXPECT_EQ(std::count(moved.begin(), moved.end(), 1), static_cast<long>(k)) << "each variable moves once";
  }
  EXPECT_EQ(morris_design(k, r, p, 11).points, d.points) << "a function of the seed";
  EXPECT_NE(morris_design(k, r, p, 12).points, d.points);
}

TEST(Morris, LinearEffectsAreRecoveredAndAVariableWithNoEffectHasZero) {
  const SensitivityDesign d = morris_design(3, 10, 4, 3);
  const auto e = morris_effects(d, evaluate(d, [](const std::vector<double>& x) { return 5 * x[0] - 2 * x[2] + 1; }));
  ASSERT_EQ(e.size(), 3u);
  EXPECT_NEAR(e[0].mu, 5.0, 1e-12);
  EXPECT_NEAR(e[0].mu_star, 5.0, 1e-12);
  EXPECT_NEAR(e[0].sigma, 0.0, 1e-12);
  EXPECT_EQ(e[1].mu_star, 0.0);
  EXPECT_EQ(e[1].count, 10u);
  EXPECT_NEAR(e[2].mu, -2.0, 1e-12);
  EXPECT_NEAR(e[2].mu_star, 2.0, 1e-12);
}

TEST(Morris, MonotoneEffectsRankInOrderAndAStepShowsAsSpread) {
  // x0 strong and curved, x1 a step (a WSP threshold: no derivative), x2 weak.
  const SensitivityDesign d = morris_design(3, 20, 4, 5);
  const auto e = morris_effects(d, evaluate(d, [](const std::vector<double>& x) {
                                  return 8 * x[0] * x[0] + (x[1] > 0.5 ? 3.0 : 0.0) + 0.5 * x[2];
                                }));
  EXPECT_GT(e[0].mu_star, e[1].mu_star);
  EXPECT_GT(e[1].mu_star, e[2].mu_star);
  EXPECT_GT(e[0].sigma, 0.1) << "non-linear";
  EXPECT_NEAR(e[2].sigma, 0.0, 1e-12) << "linear";
}

TEST(Morris, RunsThatFailedAreLeftOut) {
  const SensitivityDesign d = morris_design(2, 4, 4, 1);
  std::vector<double> y = evaluate(d, [](const std::vector<double>& x) { return x[0] + x[1]; });
  y[1] = std::nan("");  // one failed run spoils the two effects it ends
  const auto e = morris_effects(d, y);
  EXPECT_EQ(e[0].count + e[1].count, 8u - 2u);
  EXPECT_NEAR(e[0].mu, 1.0, 1e-12);
}

TEST(OneAtATime, EachVariableAloneAtLowAndHigh) {
  const SensitivityDesign d = one_at_a_time_design({0.5, 0.25});
  ASSERT_EQ(d.points.size(), 5u);
  EXPECT_EQ(d.points[0], (std::vector<double>{0.5, 0.25}));
  EXPECT_EQ(d.points[3], (std::vector<double>{0.5, 0.0}));
  const auto bars = tornado(d, evaluate(d, [](const std::vector<double>& x) { return 10 * x[0] - x[1]; }));
  EXPECT_DOUBLE_EQ(bars[0].low, -0.25);
  EXPECT_DOUBLE_EQ(bars[0].high, 9.75);
  EXPECT_DOUBLE_EQ(bars[0].swing(), 10.0);
  EXPECT_DOUBLE_EQ(bars[1].swing(), 1.0);
}

}  // namespace
}  // namespace labrador::studies
