// Study files: the runs a grid, Monte Carlo or sensitivity study makes, and its errors.
#include <gtest/gtest.h>

#include <algorithm>

#include "io/embedded_files.hpp"
#include "io/input_error.hpp"
#include "studies/study_run.hpp"
#include "studies/study_spec.hpp"

namespace labrador::studies {
namespace {

std::vector<std::string> column(const std::vector<std::vector<io::Node>>& runs, std::size_t j) {
  std::vector<std::string> out;
  for (const auto& r : runs) out.push_back(io::node_text(r[j]));
  return out;
}

std::string error_of(const std::string& toml) {
  try {
    read_study_text(toml, "study.toml");
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

constexpr std::string_view grid = R"(
base = "default"
kind = "grid"
combine = "product"
[[vary]]
key = "environment.adhesion[1].mu0"
from = 0.02
to = 0.1
step = 0.04
[[vary]]
key = "environment.initial_speed"
values = ["60 mph", "90 mph"]
)";

TEST(StudySpec, GridProductRunsEveryCombinationLastKeyFastest) {
  const auto runs = study_values(read_study_text(grid, "g.toml"));
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(column(runs, 0), (std::vector<std::string>{"0.02", "0.02", "0.06", "0.06", "0.1", "0.1"}));
  EXPECT_EQ(column(runs, 1), (std::vector<std::string>{"\"60 mph\"", "\"90 mph\"", "\"60 mph\"", "\"90 mph\"",
                                                       "\"60 mph\"", "\"90 mph\""}));
}

TEST(StudySpec, GridZipPairsTheIthValuesAndRangesTakeUnitsAndCounts) {
  const auto runs = study_values(read_study_text(R"(
base = "default"
kind = "grid"
combine = "zip"
[[vary]]
key = "environment.initial_speed"
from = 40
to = 60
count = 3
unit = "mph"
[[vary]]
key = "environment.adhesion[1].mu0"
values = [0.03, 0.05, 0.07]
)",
                                                 "z.toml"));
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(column(runs, 0), (std::vector<std::string>{"\"40 mph\"", "\"50 mph\"", "\"60 mph\""}));
  EXPECT_EQ(column(runs, 1), (std::vector<std::string>{"0.03", "0.05", "0.07"}));
}

TEST(StudySpec, MonteCarloDrawsAreReproducibleWithinBoundsAndDifferBySeed) {
  const std::string mc = R"(
base = "default"
kind = "monte_carlo"
samples = 300
seed = 5
[[vary]]
key = "environment.adhesion[1].mu0"
distribution = "normal"
mean = 0.05
standard_deviation = 0.03
min = 0.02
max = 0.09
[[vary]]
key = "environment.brake_demand.demand"
distribution = "choice"
values = ["notch 3", "emergency"]
)";
  const auto runs = study_values(read_study_text(mc, "m.toml"));
  ASSERT_EQ(runs.size(), 300u);
  for (const auto& r : runs) {
    EXPECT_GE(r[0].floating, 0.02);
    EXPECT_LE(r[0].floating, 0.09);
    EXPECT_TRUE(r[1].string == "notch 3" || r[1].string == "emergency");
  }
  EXPECT_EQ(column(runs, 0), column(study_values(read_study_text(mc, "m.toml")), 0));
  std::string other = mc;
  other.replace(other.find("seed = 5"), 8, "seed = 6");
  EXPECT_NE(column(runs, 0), column(study_values(read_study_text(other, "m.toml")), 0));
}

TEST(StudySpec, MonteCarloDrawsAreClippedToTheKeysOwnBounds) {
  // μ0 > 0 by its field: a normal reaching below 0 is clipped just above it.
  const auto runs = study_values(read_study_text(R"(
base = "default"
kind = "monte_carlo"
samples = 500
[[vary]]
key = "environment.adhesion[1].mu0"
distribution = "normal"
mean = 0.02
standard_deviation = 0.05
)",
                                                 "b.toml"));
  double lowest = 1.0;
  for (const auto& r : runs) lowest = std::min(lowest, r[0].floating);
  EXPECT_GT(lowest, 0.0);
  EXPECT_LT(lowest, 1e-300);
}

TEST(StudySpec, ErrorsNameTheKey) {
  EXPECT_NE(
      error_of("base = \"default\"\nkind = \"grid\"\n[[vary]]\nkey = \"a\"\nvalue = [1]\n").find("'vary[0].value'"),
      std::string::npos);
  EXPECT_NE(error_of("base = \"default\"\nkind = \"sweep\"\n[[vary]]\nkey = \"a\"\nvalues = [1]\n").find("'kind'"),
            std::string::npos);
  const std::string zip = error_of(
      "base = \"default\"\nkind = \"grid\"\ncombine = \"zip\"\n[[vary]]\nkey = \"a\"\n"
      "values = [1, 2]\n[[vary]]\nkey = \"b\"\nvalues = [1]\n");
  EXPECT_NE(zip.find("as many values"), std::string::npos) << zip;
  const std::string uniform = error_of(
      "base = \"default\"\nkind = \"monte_carlo\"\nsamples = 3\n[[vary]]\nkey = \"a\"\n"
      "distribution = \"uniform\"\nlow = 2\nhigh = 1\n");
  EXPECT_NE(uniform.find("'vary[0].high'"), std::string::npos) << uniform;
}

TEST(StudySpec, ABadValueInARunIsTheReadersErrorNamingKeyAndRun) {
  StudySpec s = read_study_text(
      "base = \"default\"\nkind = \"grid\"\n[[vary]]\nkey = \"environment.adhesion[1].mu0\"\n"
      "values = [-1.0]\n",
      "bad.toml");
  try {
    run_study(s, find_base_scenario(s.base, "."), 1);
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'environment.adhesion[1].mu0' = -1.0: run 1"), std::string::npos) << e.what();
  }
}

TEST(StudySpec, SensitivityRunsMorrisTrajectoriesOrEachKeyAloneOverItsRange) {
  const std::string keys = R"(
[[vary]]
key = "environment.initial_speed"
unit = "mph"
low = 40
high = 70
base = 60
[[vary]]
key = "environment.brake_demand.demand"
values = ["notch 3", "emergency"]
)";
  const StudySpec morris = read_study_text(
      "base = \"default\"\nkind = \"sensitivity\"\ntrajectories = 3\nlevels = 4\nseed = 5\n" + keys, "s.toml");
  const auto runs = study_values(morris);
  ASSERT_EQ(runs.size(), 3u * (2 + 1));
  for (const std::string& v : column(runs, 0)) {
    EXPECT_TRUE(v == "\"40 mph\"" || v == "\"50 mph\"" || v == "\"60 mph\"" || v == "\"70 mph\"") << v;  // 4 levels
  }
  const StudySpec oat =
      read_study_text("base = \"default\"\nkind = \"sensitivity\"\nmethod = \"one_at_a_time\"\n" + keys, "s.toml");
  EXPECT_EQ(column(study_values(oat), 0),
            (std::vector<std::string>{"\"60 mph\"", "\"40 mph\"", "\"70 mph\"", "\"60 mph\"", "\"60 mph\""}));
  EXPECT_EQ(column(study_values(oat), 1),
            (std::vector<std::string>{"\"notch 3\"", "\"notch 3\"", "\"notch 3\"", "\"notch 3\"", "\"emergency\""}));
  const std::string odd = error_of("base = \"default\"\nkind = \"sensitivity\"\nlevels = 3\n" + keys);
  EXPECT_NE(odd.find("'levels'"), std::string::npos) << odd;
  const std::string base =
      error_of("base = \"default\"\nkind = \"sensitivity\"\n[[vary]]\nkey = \"a\"\nlow = 1\nhigh = 2\nbase = 3\n");
  EXPECT_NE(base.find("'vary[0].base'"), std::string::npos) << base;
}

TEST(StudySpec, AlsoKeysTakeTheVariedValueTooSoSegmentsStayContiguous) {
  const std::string study = R"(
base = "class158-leaf-patch"
kind = "grid"
[[vary]]
key = "environment.adhesion[1].to"
values = ["400 m"]
)";
  const StudySpec alone = read_study_text(study, "a.toml");
  const BaseScenario base = find_base_scenario(alone.base, ".");
  EXPECT_THROW(run_study(alone, base, 1), io::InputError) << "a gap between the patch and the next segment";
  const StudySpec both = read_study_text(study + "also = [\"environment.adhesion[2].from\"]\n", "b.toml");
  const StudyResults r = run_study(both, base, 1);
  ASSERT_TRUE(r.complete());
  EXPECT_NE(resolved_study_toml(both, base.source).find("also = [ 'environment.adhesion[2].from' ]"), std::string::npos)
      << resolved_study_toml(both, base.source);
  const std::string bad =
      error_of("base = \"default\"\nkind = \"grid\"\n[[vary]]\nkey = \"a\"\nvalues = [1]\nalso = \"b\"\n");
  EXPECT_NE(bad.find("'vary[0].also'"), std::string::npos) << bad;
}

TEST(StudySpec, ShippedStudiesReadAndFindTheirBaseScenarios) {
  int studies = 0;
  for (const io::EmbeddedFile& f : io::embedded_files()) {
    if (!f.path.starts_with("studies/") || !f.path.ends_with(".toml")) continue;  // not the measured runs
    SCOPED_TRACE(std::string(f.path));
    const StudySpec s = read_study_text(f.text, std::string(f.path));
    EXPECT_FALSE(find_base_scenario(s.base, ".").document.members.empty());
    if (s.kind == StudyKind::grid || s.kind == StudyKind::monte_carlo) {
      EXPECT_GT(study_values(s).size(), 1u);
    }
    ++studies;
  }
  EXPECT_GE(studies, 3);
}

TEST(StudyRun, MonteCarloTableIsBitIdenticalOnOneAndTwoThreads) {
  const StudySpec s = read_study_text(R"(
base = "class158-leaf-patch"
kind = "monte_carlo"
samples = 6
seed = 3
latin_hypercube = true
overrun_limit = "400 m"
[set]
"environment.initial_speed" = "40 mph"
[[vary]]
key = "environment.adhesion[1].mu0"
distribution = "lognormal"
median = 0.04
sigma = 0.5
)",
                                      "mc.toml");
  const BaseScenario base = find_base_scenario(s.base, ".");
  const StudyResults one = run_study(s, base, 1);
  const StudyResults two = run_study(s, base, 2);
  EXPECT_EQ(runs_csv(s, one), runs_csv(s, two));
  EXPECT_EQ(statistics_csv(one), statistics_csv(two));
  EXPECT_EQ(overrun_csv(s, one), overrun_csv(s, two));
  ASSERT_EQ(one.size(), 6u);
  EXPECT_EQ(one.kept.size(), one.measures.size()) << "a Monte Carlo study keeps every measure for statistics.csv";
  EXPECT_EQ(one.values.size(), 6 * one.measures.size());
  EXPECT_NE(std::find(one.measures.begin(), one.measures.end(), "wheelsets.max.longest_lock_s"), one.measures.end());
}

}  // namespace
}  // namespace labrador::studies
