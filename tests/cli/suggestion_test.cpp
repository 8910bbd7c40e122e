// tests/cli/suggestion_test.cpp — "did you mean" through the real command
// line: misspelt keys, choices, adhesion conditions, signals, library names,
// --set keys and study keys each get the closest known name, and an unrelated
// word gets none.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

using Suggestion = CliTest;

// The one stderr line naming `key`, which must exist.
std::string line_of(const CommandResult& r, const std::string& key) {
  const std::vector<std::string> lines = lines_with(r.err, "'" + key + "'");
  EXPECT_EQ(lines.size(), 1u) << r.err;
  return lines.empty() ? std::string() : lines.front();
}

TEST_F(Suggestion, UnknownKeyNamesTheClosestKeyAndTheKnownOnes) {
  const fs::path file = scenario("typo.toml",
                                 "[train]\n"
                                 "preset = \"class158-tare\"\n"
                                 "[environment]\n"
                                 "initial_sped = \"75 mph\"\n");
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string line = line_of(r, "environment.initial_sped");
  EXPECT_EQ(line.rfind(file.string() + ":4:16: 'environment.initial_sped': unknown key; did you mean 'initial_speed'? "
                                       "(expected one of the keys known here: ",
                       0),
            0u)
      << line;
  EXPECT_NE(line.find("brake_demand"), std::string::npos) << line;
}

TEST_F(Suggestion, AnUnrelatedKeyGetsNoSuggestion) {
  const fs::path file = scenario("odd.toml", "[train]\npreset = \"class158-tare\"\n[environment]\nfrobnicate = 1\n");
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string line = line_of(r, "environment.frobnicate");
  EXPECT_NE(line.find("unknown key; expected one of the keys known here"), std::string::npos) << line;
  EXPECT_EQ(line.find("did you mean"), std::string::npos) << line;
}

struct Case {
  std::string name;
  std::string toml;
  std::string key;
  std::string suggestion;  // as the message quotes it
};

// Test names and failure messages show the case's name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class SuggestionOfValue : public CliTest, public ::testing::WithParamInterface<Case> {};

TEST_P(SuggestionOfValue, NamesTheClosestKnownValue) {
  const Case& c = GetParam();
  const fs::path file = scenario("typo.toml", c.toml);
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string line = line_of(r, c.key);
  EXPECT_NE(line.find("did you mean " + c.suggestion + "? (expected "), std::string::npos) << line;
}

INSTANTIATE_TEST_SUITE_P(
    Cli, SuggestionOfValue,
    ::testing::Values(Case{"preset", "[train]\npreset = \"class158-tar\"\n", "train.preset", "\"class158-tare\""},
                      Case{"output_format", "[train]\npreset = \"class153\"\n[simulation]\nformat = \"hdf\"\n",
                           "simulation.format", "\"hdf5\""},
                      Case{"wsp_channel", "[train]\npreset = \"class153\"\nall_vehicles.wsp = { channel = \"bogy\" }\n",
                           "train.all_vehicles.wsp.channel", "\"bogie\""},
                      Case{"adhesion_condition",
                           "[train]\npreset = \"class153\"\n[[adhesion_conditions]]\nname = \"greasy\"\nmu0 = 0.1\n"
                           "[[environment.adhesion]]\ncondition = \"greazy\"\n",
                           "environment.adhesion[0].condition", "\"greasy\""},
                      Case{"output_signal",
                           "[train]\npreset = \"class153\"\n[simulation]\noutputs = [\"speed\", \"creepag\"]\n",
                           "simulation.outputs[1]", "\"creepage\""},
                      Case{"output_signal_at_a_place",
                           "[train]\npreset = \"class153\"\n[simulation]\noutputs = [\"ws2.adhesoin\"]\n",
                           "simulation.outputs[0]", "\"ws2.adhesion\""}),
    [](const ::testing::TestParamInfo<Case>& param_info) { return param_info.param.name; });

TEST_F(Suggestion, MisspeltSetKeyIsNamedAsGiven) {
  const CommandResult r = labrador("run -q -o out --set environment.initial_sped=10");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string line = line_of(r, "environment.initial_sped");
  EXPECT_EQ(line.rfind("--set environment.initial_sped=10: ", 0), 0u) << line;
  EXPECT_NE(line.find("did you mean 'initial_speed'?"), std::string::npos) << line;
  EXPECT_TRUE(entries(work()).empty());
}

TEST_F(Suggestion, MisspeltLibraryNames) {
  const CommandResult run = labrador("run -q class158-leaf-pach");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("class158-leaf-pach: no such file, nor a built-in scenario of that name; did you mean "
                         "class158-leaf-patch? (expected a scenario file or one of"),
            std::string::npos)
      << run.err;
  const CommandResult show = labrador("show clas153");
  EXPECT_EQ(show.exit_code, 2);
  EXPECT_NE(show.err.find("did you mean class153?"), std::string::npos) << show.err;
  const CommandResult study = labrador("study studies/autumn-monte-carl");
  EXPECT_EQ(study.exit_code, 2);
  EXPECT_NE(study.err.find("did you mean studies/autumn-monte-carlo?"), std::string::npos) << study.err;
  const CommandResult unrelated = labrador("show zzzzzzzz");
  EXPECT_EQ(unrelated.exit_code, 2);
  EXPECT_EQ(unrelated.err.find("did you mean"), std::string::npos) << unrelated.err;
  EXPECT_TRUE(entries(work()).empty());
}

TEST_F(Suggestion, MisspeltStudyKey) {
  scenario("base.toml", "[train]\npreset = \"class153\"\n");
  const fs::path file = scenario("s.toml",
                                 "base = \"base.toml\"\nkind = \"grid\"\nsampels = 3\n"
                                 "[[vary]]\nkey = \"environment.initial_speed\"\nvalues = [\"30 mph\"]\n");
  const CommandResult r = labrador("study " + quoted(file.string()) + " -o out");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string line = line_of(r, "sampels");
  EXPECT_NE(line.find("unknown key; did you mean 'samples'?"), std::string::npos) << line;
}

}  // namespace
}  // namespace labrador::cli_test
