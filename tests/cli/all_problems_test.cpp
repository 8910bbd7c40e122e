// tests/cli/all_problems_test.cpp — one `labrador check` reports every
// problem of reading a file together (unknown keys, wrong types, units,
// ranges, cross-field rules, in different tables), each on its own line, and
// a file with very many problems gets the first 20 and a count of the rest.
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
