// tests/cli/check_study_test.cpp — `labrador check` of a study file: read
// as `labrador study` reads it, every run's scenario made, nothing run and
// nothing written; a study whose runs would be refused is refused here.
#include <gtest/gtest.h>

#include <string>

#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

using CheckStudy = CliTest;

constexpr const char* grid =
    "name = \"t\"\n"
    "base = \"class158-leaf-patch\"\n"
    "kind = \"grid\"\n"
    "[[vary]]\n"
    "key = \"environment.adhesion[1].mu0\"\n"
    "values = [0.02, 0.04, ";

TEST_F(CheckStudy, AGoodStudyIsCheckedRunByRunWithoutRunning) {
  const fs::path file = scenario("good.toml", std::string(grid) + "0.06]\n");
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("OK — 3 runs over"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(work() / "results")) << "check writes nothing";
}

TEST_F(CheckStudy, ARunTheStudyWouldRefuseIsRefusedByCheck) {
  // μ0 = 5 is past the key's bounds: the third run's scenario is invalid.
  const fs::path file = scenario("bad-run.toml", std::string(grid) + "5.0]\n");
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find("mu0"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("OK"), std::string::npos) << r.out;
}

TEST_F(CheckStudy, AStudyFilesOwnMistakeIsReportedAtItsLine) {
  const fs::path file = scenario("typo.toml", std::string(grid) + "0.06]\nsampels = 3\n");  // line 7
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(file.string() + ":7:"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("'train'"), std::string::npos) << "not read as a scenario:\n" << r.err;
}

}  // namespace
}  // namespace labrador::cli_test
