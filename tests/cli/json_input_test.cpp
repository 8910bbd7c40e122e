// tests/cli/json_input_test.cpp — a JSON scenario through the real command
// line: `check` and `run` take a file ending in .json, and its problems name
// the JSON path; `params --json` lists the train set-up keys.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

using CliJson = CliTest;

const std::string two_units_json = R"({
  "name": "two units, sander on each leading car",
  "train": {"preset": "class158-tare", "units": 2,
            "overrides": [{"unit_vehicle": 1, "sander": {"wheelsets": [1]}}]},
  "environment": {"initial_speed": "30 mph"}
})";

TEST_F(CliJson, CheckAndRunTakeAJsonScenario) {
  const fs::path file = scenario("two.json", two_units_json);
  const CommandResult check = labrador("check " + quoted(file.string()));
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find("OK"), std::string::npos) << check.out;
  EXPECT_NE(check.out.find("4 vehicle(s), 16 wheelsets"), std::string::npos) << check.out;

  const CommandResult run = labrador("run -q -o out " + quoted(file.string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string echo = read_text(work() / "out" / "scenario.resolved.toml");
  EXPECT_NE(echo.find("initial_speed = 13.4112"), std::string::npos) << "30 mph in m/s";
}

TEST_F(CliJson, ProblemsNameTheJsonPath) {
  const fs::path file = scenario("bad.json", R"({"train": {"vehicles": [{}, {"mass": "-3 t"}]}})");
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2);
  const std::vector<std::string> lines = lines_with(r.err, "'train.vehicles[1].mass'");
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind(file.string() + ": 'train.vehicles[1].mass' = \"-3 t\": expected a value ≥ 1000 kg", 0), 0u)
      << lines[0];
}

TEST_F(CliJson, ParamsJsonListsTheTrainSetUpKeys) {
  const CommandResult r = labrador("params --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::set<std::string> keys;
  for (const nlohmann::json& row : nlohmann::json::parse(r.out)) keys.insert(row["key"].get<std::string>());
  for (const char* key : {"train.preset", "train.units", "train.all_vehicles", "train.overrides[].vehicle",
                          "train.overrides[].unit_vehicle", "train.overrides[].vehicle_name"}) {
    EXPECT_EQ(keys.count(key), 1u) << key;
  }
}

}  // namespace
}  // namespace labrador::cli_test
