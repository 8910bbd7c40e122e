// Study statistics against values worked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "studies/study_statistics.hpp"

namespace labrador::studies {
namespace {

TEST(StudyStatistics, PercentilesOfAKnownList) {
  // 1 … 11: type-7 percentile p is 1 + 10p.
  std::vector<double> x;
  for (int i = 11; i >= 1; --i) x.push_back(i);
  x.push_back(std::nan(""));  // a measure a run lacks is left out
  const MeasureStatistics s = measure_statistics(x);
  EXPECT_EQ(s.count, 11u);
  EXPECT_DOUBLE_EQ(s.mean, 6.0);
  EXPECT_DOUBLE_EQ(s.standard_deviation, std::sqrt(11.0));  // Σ(i − 6)² / 10 = 110 / 10
  EXPECT_DOUBLE_EQ(s.p5, 1.5);
  EXPECT_DOUBLE_EQ(s.p50, 6.0);
  EXPECT_DOUBLE_EQ(s.p95, 10.5);
  EXPECT_DOUBLE_EQ(s.p99, 10.9);
  const std::vector<double> two = {1.0, 3.0};
  EXPECT_DOUBLE_EQ(percentile(two, 0.25), 1.5);
}

TEST(StudyStatistics, WilsonIntervalOfAKnownCase) {
  // 5 of 20 at 95 %: 0.1119 – 0.4687 (Newcombe 1998, method 3).
  const Proportion p = wilson_interval(5, 20);
  EXPECT_DOUBLE_EQ(p.estimate, 0.25);
  EXPECT_NEAR(p.lower, 0.1119, 5e-5);
  EXPECT_NEAR(p.upper, 0.4687, 5e-5);
  // None of 10: [0, 0.2775] (z²/(n + z²)), not the normal approximation's [0, 0].
  const Proportion none = wilson_interval(0, 10);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, 3.8415 / 13.8415, 1e-4);
  EXPECT_EQ(wilson_interval(10, 10).upper, 1.0);
}

TEST(StudyStatistics, ConvergenceIsReportedAt10_20_50_100AndAtTheEnd) {
  std::vector<bool> exceeds(230);
  for (std::size_t i = 0; i < exceeds.size(); i += 4) exceeds[i] = true;
  const std::vector<Proportion> c = convergence(exceeds);
  std::vector<std::size_t> trials;
  for (const Proportion& p : c) trials.push_back(p.trials);
  EXPECT_EQ(trials, (std::vector<std::size_t>{10, 20, 50, 100, 200, 230}));
  EXPECT_EQ(c[1].successes, 5u);
  EXPECT_EQ(c.back().successes, 58u);
}

}  // namespace
}  // namespace labrador::studies
