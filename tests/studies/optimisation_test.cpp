// Optimisation studies: the optimisers find optima known in closed form.
//
// The base is the validation's ideal stop (one car, constant 9 %g, no drag,
// instantaneous brake, no WSP): its stopping distance is v²/(2a) with
// a = 0.09 g, smooth in the initial speed v, so the speed that stops in
// 500 m is √(2 a · 500 m) = 29.709 m/s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "io/input_error.hpp"
#include "studies/optimisation.hpp"

namespace labrador::studies {
namespace {

const double deceleration = 0.09 * 9.80665;  // 9 %g [m/s²]

std::string speed_study(const std::string& method, const std::string& rest) {
  return "base = \"validation/ideal-stop\"\nkind = \"optimisation\"\nmethod = \"" + method +
         "\"\nmax_evaluations = 50\n[[vary]]\nkey = \"environment.initial_speed\"\nunit = \"m/s\"\n" + rest;
}

OptimisationResult optimise_text(const std::string& toml, unsigned threads = 1) {
  const StudySpec s = read_study_text(toml, "study.toml");
  return optimise(s, find_base_scenario(s.base, "."), threads);
}

std::string error_of(const std::string& toml) {
  try {
    read_study_text(toml, "study.toml");
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Optimisation, GlobalAndLocalMethodsFindTheSpeedThatStopsInATargetDistance) {
  const double v_star = std::sqrt(2 * deceleration * 500.0);
  for (const std::string method : {"direct", "cobyla", "crs2"}) {
    SCOPED_TRACE(method);
    const OptimisationResult r = optimise_text(speed_study(
        method, "min = 10\nmax = 40\nstart = 15\n[[objective]]\nmeasure = \"stopping_distance_m\"\ntarget = 500\n"));
    EXPECT_LE(r.x.size(), 50u);
    EXPECT_NEAR(r.x[r.best][0], v_star, 0.05);
    // The best is the evaluation nearest the target.
    for (const auto& f : r.objectives) EXPECT_GE(f[0], r.objectives[r.best][0]);
  }
}

TEST(Optimisation, AnOptimumAtABoundAndOneSetByAConstraint) {
  const OptimisationResult bound =
      optimise_text(speed_study("direct", "min = 20\nmax = 30\n[[objective]]\nmeasure = \"stopping_distance_m\"\n"));
  EXPECT_NEAR(bound.x[bound.best][0], 20.0, 0.02);
  // Shortest stop with the stop taking at least 30 s: v = a · 30 s = 26.48 m/s.
  const OptimisationResult constrained =
      optimise_text(speed_study("direct",
                                "min = 20\nmax = 30\n[[objective]]\nmeasure = \"stopping_distance_m\"\n"
                                "[[constraint]]\nmeasure = \"stopping_time_s\"\nmin = 30\n"));
  EXPECT_EQ(constrained.violation[constrained.best], 0.0);
  EXPECT_NEAR(constrained.x[constrained.best][0], deceleration * 30.0, 0.1);
  EXPECT_TRUE(std::any_of(constrained.violation.begin(), constrained.violation.end(), [](double v) { return v > 0; }));
}

constexpr std::string_view trade_off = R"(
base = "validation/ideal-stop"
kind = "optimisation"
population = 12
generations = 5
seed = 7
[[vary]]
key = "environment.initial_speed"
unit = "m/s"
min = 15
max = 35
[[vary]]
key = "environment.brake_demand.demand"
unit = "%g"
min = 5
max = 9
[[objective]]
measure = "stopping_distance_m"
[[objective]]
measure = "initial_speed_m_s"
sense = "maximise"
)";

// Faster starts stop longer: the front of (distance, speed) is a rising curve
// that no evaluation dominates, over most of the speed range.
TEST(Optimisation, ParetoFrontIsNonDominatedAndSpansTheTradeOff) {
  const OptimisationResult r = optimise_text(std::string(trade_off), 2);
  EXPECT_EQ(r.x.size(), 12u * 6u);
  ASSERT_GE(r.pareto.size(), 4u);
  for (const std::size_t i : r.pareto) {
    for (std::size_t j = 0; j < r.objectives.size(); ++j) {
      const auto& a = r.objectives[j];
      const auto& b = r.objectives[i];
      EXPECT_FALSE(a[0] <= b[0] && a[1] <= b[1] && (a[0] < b[0] || a[1] < b[1])) << j + 1 << " dominates " << i + 1;
    }
  }
  const auto distance = static_cast<std::size_t>(
      std::find(r.runs.measures.begin(), r.runs.measures.end(), "stopping_distance_m") - r.runs.measures.begin());
  std::vector<std::pair<double, double>> front;  // (speed, distance)
  for (const std::size_t i : r.pareto) front.emplace_back(r.x[i][0], r.runs.row(i)[distance]);
  std::sort(front.begin(), front.end());
  for (std::size_t k = 1; k < front.size(); ++k) EXPECT_GT(front[k].second, front[k - 1].second);
  EXPECT_LT(front.front().first, 18.0);
  EXPECT_GT(front.back().first, 31.0);
}

TEST(Optimisation, SameFileSameHistoryWithOneOrTwoThreads) {
  const OptimisationResult one = optimise_text(std::string(trade_off), 1);
  const OptimisationResult two = optimise_text(std::string(trade_off), 2);
  EXPECT_EQ(one.x, two.x);
  const StudySpec s = read_study_text(std::string(trade_off), "study.toml");
  EXPECT_EQ(runs_csv(s, one.runs), runs_csv(s, two.runs));
  EXPECT_EQ(one.pareto, two.pareto);
}

TEST(Optimisation, StudyFileErrorsNameTheKey) {
  const auto study = [](const std::string& top, const std::string& bounds, const std::string& objectives) {
    return error_of("base = \"default\"\nkind = \"optimisation\"\n" + top +
                    "[[vary]]\nkey = \"environment.initial_speed\"\n" + bounds + objectives);
  };
  const std::string distance = "[[objective]]\nmeasure = \"stopping_distance_m\"\n";
  const std::string two = distance + "[[objective]]\nmeasure = \"stopping_time_s\"\n";
  EXPECT_NE(study("", "min = 3\nmax = 1\n", distance).find("'vary[0].max'"), std::string::npos);
  const std::string measure = study("", "min = 1\nmax = 3\n", "[[objective]]\nmeasure = \"stopping\"\n");
  EXPECT_NE(measure.find("'objective[0].measure' = \"stopping\""), std::string::npos) << measure;
  EXPECT_NE(study("", "min = 1\nmax = 3\n", "").find("'objective'"), std::string::npos);
  const std::string population = study("population = 10\n", "min = 1\nmax = 3\n", two);
  EXPECT_NE(population.find("'population' = 10"), std::string::npos) << population;
  const std::string method = study("method = \"nsga2\"\n", "min = 1\nmax = 3\n", distance);
  EXPECT_NE(method.find("'method' = \"nsga2\""), std::string::npos) << method;
}

}  // namespace
}  // namespace labrador::studies
