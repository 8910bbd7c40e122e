// tests/cli/library_commands_test.cpp — `labrador --version`, `list`,
// `run NAME` and `show NAME` through the real command line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "cli/cli_support.hpp"
#include "io/embedded_files.hpp"

namespace labrador::cli_test {
namespace {

using LibraryCommands = CliTest;

std::string scenario_of(const fs::path& dir) {
  return nlohmann::json::parse(read_text(dir / "summary.json"))["scenario"].get<std::string>();
}

TEST_F(LibraryCommands, VersionNamesTheProjectVersion) {
  const CommandResult r = labrador("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(^labrador \d+\.\d+\.\d+)"))) << r.out;
}

TEST_F(LibraryCommands, ListGivesPresetsAndScenariosWithTheirTitles) {
  const CommandResult r = labrador("list");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(lines_with(r.out, "  class158-tare ").size(), 1u) << r.out;
  EXPECT_EQ(lines_with(r.out, "British Rail Class 153, single-car DMU.").size(), 1u) << r.out;
  const auto leaf = lines_with(r.out, "class158-leaf-patch");
  ASSERT_EQ(leaf.size(), 1u) << r.out;
  EXPECT_NE(leaf.front().find("Class 158 2-car, 60 mph, notch 3, 20 m leaf patch"), std::string::npos) << leaf.front();
  EXPECT_EQ(lines_with(r.out, "  default ").size(), 1u) << r.out;
  EXPECT_EQ(lines_with(r.out, "validation/ideal-stop").size(), 1u) << r.out;
  EXPECT_TRUE(entries(work()).empty()) << "list writes nothing";
}

TEST_F(LibraryCommands, RunByNameRunsTheLibraryScenarioAndSaysSo) {
  const CommandResult r = labrador("run class158-leaf-patch");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("running scenarios/library/class158-leaf-patch.toml (built in)"), std::string::npos) << r.out;
  EXPECT_EQ(scenario_of(work() / "results" / "class158-leaf-patch"),
            "Class 158 2-car, 60 mph, notch 3, 20 m leaf patch");
}

TEST_F(LibraryCommands, AFileOfTheSameNameWins) {
  write_text(work() / "class158-leaf-patch", "name = \"mine\"\n[train]\npreset = \"class158-tare\"\n");
  const CommandResult r = labrador("run -q class158-leaf-patch -o out");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(scenario_of(work() / "out"), "mine");
}

TEST_F(LibraryCommands, AnUnknownNameListsTheKnownOnes) {
  const CommandResult r = labrador("run -q no-such-scenario");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no-such-scenario: no such file, nor a built-in scenario"), std::string::npos) << r.err;
  for (const char* known : {"default", "class158-leaf-patch", "validation/ideal-stop"}) {
    EXPECT_NE(r.err.find(known), std::string::npos) << known << "\n" << r.err;
  }
  EXPECT_TRUE(entries(work()).empty()) << "nothing is written";
}

TEST_F(LibraryCommands, APresetIsNotRunnable) {
  const CommandResult r = labrador("run -q class158-tare");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("train preset"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("preset = \"class158-tare\""), std::string::npos) << r.err;
}

TEST_F(LibraryCommands, ShowPrintsTheTomlAUserCanStartFrom) {
  const CommandResult r = labrador("show class158-leaf-patch");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, std::string(*io::find_embedded_file("library/class158-leaf-patch.toml")));

  write_text(work() / "mine.toml", r.out);
  ASSERT_EQ(labrador("run -q mine.toml -o mine").exit_code, 0);
  ASSERT_EQ(labrador("run -q class158-leaf-patch -o named").exit_code, 0);
  EXPECT_EQ(read_text(work() / "mine" / "timeseries.csv"), read_text(work() / "named" / "timeseries.csv"));

  const CommandResult preset = labrador("show class158-tare");
  EXPECT_EQ(preset.exit_code, 0) << preset.err;
  EXPECT_EQ(preset.out, std::string(*io::find_embedded_file("presets/class158-tare.toml")));
}

TEST_F(LibraryCommands, ShowOfAnUnknownNameIsBadInput) {
  const CommandResult r = labrador("show nothing-like-it");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nothing-like-it"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("class158-leaf-patch"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace labrador::cli_test
