// tests/cli/quoting_test.cpp — a choice or a name that TOML reads as a
// boolean or a number (reference = true, in a file or a --set) is answered
// with how to write it as the string it names, and an empty output directory
// name is refused rather than taken for the default.
#include <gtest/gtest.h>

#include <string>

#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

using Quoting = CliTest;

TEST_F(Quoting, AChoiceGivenUnquotedInASetSaysHowToQuoteIt) {
  const CommandResult r = labrador("run -q --set train.all_vehicles.wsp.reference=true -o out");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("a TOML boolean, not the string \"true\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--set 'train.all_vehicles.wsp.reference=\"true\"'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("expected one of \"true\", \"estimated\""), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work() / "out"));
  // Quoted as the hint says, it runs.
  EXPECT_EQ(labrador("run -q --set 'train.all_vehicles.wsp.reference=\"true\"' -o out").exit_code, 0);
}

TEST_F(Quoting, AChoiceOrNameGivenUnquotedInAFileSaysToQuoteIt) {
  const fs::path file = scenario("unquoted.toml",
                                 "name = 158\n"
                                 "[train]\n"
                                 "preset = \"class158-tare\"\n"
                                 "all_vehicles = { wsp = { reference = true } }\n");
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const auto name = lines_with(r.err, "'name'");
  ASSERT_EQ(name.size(), 1u) << r.err;
  EXPECT_NE(name.front().find(file.string() + ":1:"), std::string::npos) << name.front();
  EXPECT_NE(name.front().find("a TOML number, not the string \"158\": write it in double quotes"), std::string::npos)
      << name.front();
  const auto reference = lines_with(r.err, "'train.all_vehicles.wsp.reference'");
  ASSERT_EQ(reference.size(), 1u) << r.err;
  EXPECT_NE(reference.front().find("write it in double quotes"), std::string::npos) << reference.front();
  EXPECT_EQ(reference.front().find("--set"), std::string::npos) << "the file is not a command line";
}

TEST_F(Quoting, AnEmptyOutputDirectoryIsRefused) {
  for (const std::string args :
       {"run -q -o ''", "run -q --output ''", "validate -q -o ''", "study studies/class158-mu0-wsp-sanders -q -o ''"}) {
    const CommandResult r = labrador(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("not an empty name"), std::string::npos) << args << "\n" << r.err;
  }
  // CLI11 takes --output= for the option without its value.
  const CommandResult r = labrador("run -q --output=");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--output"), std::string::npos) << r.err;
  EXPECT_TRUE(entries(work()).empty()) << "nothing may be written";
}

}  // namespace
}  // namespace labrador::cli_test
