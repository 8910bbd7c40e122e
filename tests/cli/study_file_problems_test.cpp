// tests/cli/study_file_problems_test.cpp — a study file's mistakes as a user
// meets them: a misplaced distribution key is offered the distribution's own,
// a misspelt kind is the one problem reported, and a key the base scenario
// does not have is reported at the study file's line.
#include <gtest/gtest.h>

#include <string>

#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

using StudyFileProblems = CliTest;

constexpr const char* header =
    "name = \"t\"\n"
    "base = \"class158-leaf-patch\"\n";

TEST_F(StudyFileProblems, AKeyOfAnotherDistributionIsOfferedThisOnesKey) {
  const fs::path file = scenario("lognormal.toml", std::string(header) +
                                                       "kind = \"monte_carlo\"\n"
                                                       "samples = 2\n"
                                                       "[[vary]]\n"
                                                       "key = \"environment.adhesion[1].mu0\"\n"
                                                       "distribution = \"lognormal\"\n"
                                                       "mean = 0.03\n"  // 8
                                                       "sigma = 0.3\n");
  const CommandResult r = labrador("study -q " + quoted(file.string()) + " -o out");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const auto mean = lines_with(r.err, "'vary[0].mean'");
  ASSERT_EQ(mean.size(), 1u) << r.err;
  EXPECT_EQ(mean.front().rfind(file.string() + ":8:", 0), 0u) << mean.front();
  EXPECT_NE(mean.front().find("did you mean 'median'?"), std::string::npos) << mean.front();
}

TEST_F(StudyFileProblems, AMisspeltKindIsTheOneProblemReported) {
  const fs::path file = scenario("kind.toml", std::string(header) +
                                                  "kind = \"monte_carl\"\n"  // 3
                                                  "samples = 4\n"
                                                  "[[vary]]\n"
                                                  "key = \"environment.adhesion[1].mu0\"\n"
                                                  "distribution = \"uniform\"\n"
                                                  "low = 0.02\n"
                                                  "high = 0.06\n");
  const CommandResult r = labrador("study -q " + quoted(file.string()) + " -o out");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const auto lines = lines_with(r.err, file.string());
  ASSERT_EQ(lines.size(), 1u) << "a kind's typo must not cascade into the keys of another kind:\n" << r.err;
  EXPECT_EQ(lines.front().rfind(file.string() + ":3:", 0), 0u) << lines.front();
  EXPECT_NE(lines.front().find("did you mean \"monte_carlo\"?"), std::string::npos) << lines.front();
}

TEST_F(StudyFileProblems, AKeyTheBaseScenarioLacksIsReportedAtTheStudyFilesLine) {
  const fs::path file = scenario("vary.toml", std::string(header) +
                                                  "kind = \"grid\"\n"
                                                  "[[vary]]\n"
                                                  "key = \"environment.initial_sped\"\n"  // 5
                                                  "unit = \"mph\"\n"
                                                  "from = 50.0\n"
                                                  "to = 60.0\n"
                                                  "step = 10.0\n");
  const CommandResult r = labrador("study -q " + quoted(file.string()) + " -o out");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const auto lines = lines_with(r.err, "'environment.initial_sped'");
  ASSERT_FALSE(lines.empty()) << r.err;
  EXPECT_EQ(lines.front().rfind(file.string() + ":5:", 0), 0u) << lines.front();
  EXPECT_NE(lines.front().find("did you mean 'initial_speed'"), std::string::npos) << lines.front();
}

}  // namespace
}  // namespace labrador::cli_test
