// tests/cli/train_required_test.cpp — a scenario must say what train it is:
// an empty file, a bare [train], a JSON {} or a JSON array are refused with a
// message that says what to write; the built-in default, and --set on it, run.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

struct Case {
  std::string name;
  std::string file;
  std::string text;
};

// Test names and failure messages show the case's name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class TrainRequired : public CliTest, public ::testing::WithParamInterface<Case> {};

TEST_P(TrainRequired, CheckAndRunRefuseSayingWhatToWrite) {
  const fs::path file = scenario(GetParam().file, GetParam().text);
  for (const std::string command : {"check ", "run -q -o out "}) {
    const CommandResult r = labrador(command + quoted(file.string()));
    EXPECT_EQ(r.exit_code, 2) << command << r.err;
    EXPECT_EQ(r.err.rfind(file.string() + ":", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("train.preset = \"class158-tare\""), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("[[train.vehicles]]"), std::string::npos) << r.err;
    EXPECT_TRUE(entries(work()).empty()) << command;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cli, TrainRequired,
    ::testing::Values(Case{"empty_file", "empty.toml", ""}, Case{"comments_only", "comments.toml", "# nothing here\n"},
                      Case{"bare_train", "bare.toml", "[train]\n"},
                      Case{"train_without_vehicles", "units.toml", "[train]\nunits = 2\n"},
                      Case{"environment_only", "env.toml", "[environment]\ninitial_speed = \"60 mph\"\n"},
                      Case{"json_empty_object", "empty.json", "{}"},
                      Case{"json_bare_train", "train.json", "{\"train\": {}}"},
                      Case{"json_array", "array.json", "[{\"train\": {\"preset\": \"class153\"}}]"}),
    [](const ::testing::TestParamInfo<Case>& param_info) { return param_info.param.name; });

using TrainGiven = CliTest;

TEST_F(TrainGiven, ThePresetOrTheVehiclesAreEnough) {
  const fs::path preset = scenario("preset.toml", "[train]\npreset = \"class153\"\n");
  const fs::path vehicles = scenario("vehicles.toml", "[[train.vehicles]]\nname = \"A\"\n");
  const fs::path json = scenario("preset.json", "{\"train\": {\"preset\": \"class153\"}}");
  for (const fs::path& f : {preset, vehicles, json}) {
    const CommandResult r = labrador("check " + quoted(f.string()));
    EXPECT_EQ(r.exit_code, 0) << f << r.err;
  }
}

TEST_F(TrainGiven, TheDefaultScenarioAndSetOnItRun) {
  EXPECT_EQ(labrador("run -q -o a").exit_code, 0);
  const CommandResult r = labrador("run -q -o b --set 'environment.initial_speed=\"30 mph\"'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(work()), (std::set<std::string>{"a", "b"}));
}

TEST_F(TrainGiven, SetCanNameTheTrainOfAFileWithout) {
  const fs::path file = scenario("env.toml", "[environment]\ninitial_speed = \"30 mph\"\n");
  const CommandResult r = labrador("run -q -o out " + quoted(file.string()) + " --set train.preset=class153");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(TrainGiven, ANoTrainProblemIsReportedWithTheOthers) {
  const fs::path file = scenario("two.toml", "[environment]\ninitial_sped = \"30 mph\"\n");
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines_with(r.err, "'environment.initial_sped'").size(), 1u) << r.err;
  EXPECT_EQ(lines_with(r.err, "does not say what train").size(), 1u) << r.err;
}

}  // namespace
}  // namespace labrador::cli_test
