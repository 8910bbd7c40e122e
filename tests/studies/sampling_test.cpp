// Monte Carlo draws: reproducible from (seed, run, variable), distributed as asked, within bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "studies/sampling.hpp"
#include "studies/study_statistics.hpp"

namespace labrador::studies {
namespace {

constexpr std::size_t n = 20000;

Distribution dist(DistributionKind kind, double a = 0.0, double b = 1.0, double c = 0.0) {
  Distribution d;
  d.kind = kind;
  d.a = a;
  d.b = b;
  d.c = c;
  return d;
}

TEST(Sampling, UniformAndNormalSampleMeansAreWithinStatisticalTolerance) {
  Distribution u = dist(DistributionKind::uniform, 2.0, 5.0);
  const MeasureStatistics su = measure_statistics(sample(u, 7, 0, n, false));
  // σ of the mean: (b − a)/√12/√n ≈ 0.006; 5σ.
  EXPECT_NEAR(su.mean, 3.5, 5 * 3.0 / std::sqrt(12.0 * n));
  EXPECT_NEAR(su.standard_deviation, 3.0 / std::sqrt(12.0), 0.02);

  Distribution g = dist(DistributionKind::normal, 10.0, 2.0);
  const MeasureStatistics sg = measure_statistics(sample(g, 7, 1, n, false));
  EXPECT_NEAR(sg.mean, 10.0, 5 * 2.0 / std::sqrt(double(n)));
  EXPECT_NEAR(sg.standard_deviation, 2.0, 0.05);
  EXPECT_NEAR(sg.p50, 10.0, 0.1);
}

TEST(Sampling, LognormalMedianAndTriangularMeanAreAsGiven) {
  Distribution l = dist(DistributionKind::lognormal, 0.04, 0.5);
  EXPECT_NEAR(measure_statistics(sample(l, 3, 0, n, false)).p50, 0.04, 0.001);
  Distribution t = dist(DistributionKind::triangular, 0.0, 1.0, 4.0);
  EXPECT_NEAR(measure_statistics(sample(t, 3, 1, n, false)).mean, 5.0 / 3.0, 0.03);
}

TEST(Sampling, ChoiceFollowsItsWeights) {
  Distribution c = dist(DistributionKind::choice);
  c.weights = {0.7, 0.3};
  const std::vector<double> x = sample(c, 11, 0, n, false);
  const auto second = static_cast<double>(std::count(x.begin(), x.end(), 1.0));
  EXPECT_NEAR(second / n, 0.3, 0.015);
  EXPECT_TRUE(std::all_of(x.begin(), x.end(), [](double v) { return v == 0.0 || v == 1.0; }));
}

TEST(Sampling, DrawsAreClippedToTheirBounds) {
  Distribution g = dist(DistributionKind::normal, 0.05, 0.05);
  g.min = 0.01;
  g.max = 0.08;
  const std::vector<double> x = sample(g, 5, 0, 2000, false);
  EXPECT_EQ(*std::min_element(x.begin(), x.end()), 0.01);  // the normal reaches past both bounds
  EXPECT_EQ(*std::max_element(x.begin(), x.end()), 0.08);
}

TEST(Sampling, DependsOnSeedRunAndVariableAloneAndSeedsDiffer) {
  Distribution u = dist(DistributionKind::uniform, 0.0, 1.0);
  const std::vector<double> a = sample(u, 42, 3, 100, true);
  EXPECT_EQ(a, sample(u, 42, 3, 100, true));
  EXPECT_NE(a, sample(u, 43, 3, 100, true));
  EXPECT_NE(a, sample(u, 42, 4, 100, true));
  EXPECT_EQ(uniform01(42, 17, 3), uniform01(42, 17, 3));
  EXPECT_NE(uniform01(42, 17, 3), uniform01(42, 18, 3));
}

TEST(Sampling, LatinHypercubePutsOneDrawInEachStratum) {
  const std::vector<double> u = uniforms(9, 0, 50, true);
  std::vector<int> strata(50, 0);
  for (const double x : u) ++strata[static_cast<std::size_t>(x * 50)];
  EXPECT_TRUE(std::all_of(strata.begin(), strata.end(), [](int c) { return c == 1; }));
}

TEST(Sampling, NormalQuantileMatchesKnownValues) {
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-13);
  EXPECT_NEAR(normal_quantile(0.001), -3.090232306167814, 1e-12);
}

}  // namespace
}  // namespace labrador::studies
