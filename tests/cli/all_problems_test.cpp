// tests/cli/all_problems_test.cpp — one `labrador check` reports every
// problem of reading a file together (unknown keys, wrong types, units,
// ranges, cross-field rules, in different tables), each on its own line, and
// a file with very many problems gets the first 20 and a count of the rest.
// Those only compiling finds (segments, names, resource limits) come in the
// same report, each at the line that wrote the value.
#include <gtest/gtest.h>

#include <string>

#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

using AllProblems = CliTest;

TEST_F(AllProblems, ProblemsOfDifferentKindsAndTablesAreReportedTogether) {
  const fs::path file = scenario("many.toml",
                                 "[train]\n"
                                 "preset = \"class158-tare\"\n"
                                 "all_vehicles = { mass = \"-3 t\" }\n"  // 3: range
                                 "[environment]\n"
                                 "initial_speed = true\n"                // 5: type
                                 "rail_temperature = \"20 furlongs\"\n"  // 6: unit
                                 "initial_sped = 3\n"                    // 7: unknown key
                                 "[simulation]\n"
                                 "time_step = \"50 ms\"\n"
                                 "output_interval = \"10 ms\"\n"  // 10: cross-field rule
                                 "[[adhesion_conditions]]\n"
                                 "name = \"greasy\"\n"
                                 "mu0 = 2\n");  // 13: range
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string at = file.string() + ":";
  for (const auto& [line, key] : std::vector<std::pair<int, std::string>>{{3, "train.all_vehicles.mass"},
                                                                          {5, "environment.initial_speed"},
                                                                          {6, "environment.rail_temperature"},
                                                                          {7, "environment.initial_sped"},
                                                                          {10, "simulation.output_interval"},
                                                                          {13, "adhesion_conditions[0].mu0"}}) {
    const auto lines = lines_with(r.err, "'" + key + "'");
    ASSERT_EQ(lines.size(), 1u) << key << "\n" << r.err;
    EXPECT_EQ(lines.front().rfind(at + std::to_string(line) + ":", 0), 0u) << lines.front();
  }
  EXPECT_EQ(lines_with(r.err, at).size(), 6u) << r.err;
}

TEST_F(AllProblems, ProblemsOfEveryStageAreReportedTogetherAtTheirLines) {
  const fs::path file = scenario("stages.toml",
                                 "[train]\n"
                                 "preset = \"class158-tare\"\n"
                                 "[[train.overrides]]\n"
                                 "vehicle = 2\n"
                                 "sander = { wheelsets = [9] }\n"  // 5: a wheelset the vehicle lacks
                                 "[environment]\n"
                                 "initial_sped = 3\n"  // 7: unknown key
                                 "[[environment.adhesion]]\n"
                                 "to = 100.0\n"
                                 "condition = \"dry\"\n"
                                 "[[environment.adhesion]]\n"
                                 "from = 200.0\n"          // 12: a gap
                                 "condition = \"wett\"\n"  // 13: unknown condition
                                 "[simulation]\n"
                                 "time_step = \"0.01 ms\"\n"  // 15: a run too long (resource limit)
                                 "time_limit = \"3600 s\"\n");
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string at = file.string() + ":";
  for (const auto& [line, key] : std::vector<std::pair<int, std::string>>{{5, "train.vehicles[1].sander.wheelsets"},
                                                                          {7, "environment.initial_sped"},
                                                                          {12, "environment.adhesion[1].from"},
                                                                          {13, "environment.adhesion[1].condition"},
                                                                          {15, "simulation.time_step"}}) {
    const auto lines = lines_with(r.err, "'" + key + "'");
    ASSERT_EQ(lines.size(), 1u) << key << "\n" << r.err;
    EXPECT_EQ(lines.front().rfind(at + std::to_string(line) + ":", 0), 0u) << lines.front();
  }
  EXPECT_EQ(lines_with(r.err, at).size(), 5u) << r.err;
  EXPECT_EQ(lines_with(r.err, "did you mean \"wet\"").size(), 1u) << r.err;
}

TEST_F(AllProblems, AProblemThatFollowsFromOneReportedIsNotReportedAgain) {
  // `to` unread leaves the first segment endless: the second's start is no
  // second problem.
  const fs::path file = scenario("cascade.toml",
                                 "[train]\n"
                                 "preset = \"class153\"\n"
                                 "[[environment.adhesion]]\n"
                                 "to = \"100 furlongs\"\n"
                                 "condition = \"dry\"\n"
                                 "[[environment.adhesion]]\n"
                                 "from = 100.0\n"
                                 "condition = \"wet\"\n");
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lines_with(r.err, file.string() + ":").size(), 1u) << r.err;
  EXPECT_EQ(lines_with(r.err, "'environment.adhesion[0].to'").size(), 1u) << r.err;
}

TEST_F(AllProblems, AVehicleKeyOfAllVehiclesIsReportedOnceAtItsLine) {
  const fs::path file = scenario("all.toml",
                                 "[train]\n"
                                 "preset = \"class158-tare\"\n"
                                 "[train.all_vehicles]\n"
                                 "sander.wheelsets = [7]\n");
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const auto lines = lines_with(r.err, file.string() + ":");
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines.front().rfind(file.string() + ":4:", 0), 0u) << lines.front();
}

TEST_F(AllProblems, ManyProblemsAreCutAtTwentyWithACount) {
  std::string text = "[train]\npreset = \"class153\"\n[environment]\n";
  for (int i = 0; i < 25; ++i) text += "unknown_" + std::to_string(i) + " = 1\n";
  const fs::path file = scenario("lots.toml", text);
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines_with(r.err, "unknown key").size(), 20u) << r.err;
  EXPECT_EQ(lines_with(r.err, "(and 5 more problems)").size(), 1u) << r.err;
}

}  // namespace
}  // namespace labrador::cli_test
