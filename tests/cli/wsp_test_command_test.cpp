// `labrador wsp-test` through the real executable: the default programme
// needs no working directory of the repository, and a bad one is refused.
#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

class WspTestCommand : public CliTest {};

TEST_F(WspTestCommand, TheBuiltInProgrammeRunsAwayFromTheSourceTreeAndWritesEachCasesFigures) {
  // work/ is a fresh directory with no scenarios/ in it: the criteria come from the binary.
  const CommandResult r = labrador("wsp-test -q -j 2 -o out");
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 4) << r.err;  // 4: a case failed its criteria
  const std::set<std::string> files = entries(work() / "out");
  EXPECT_TRUE(files.contains("wsp-test.csv"));
  EXPECT_TRUE(files.contains("report.html"));
  EXPECT_TRUE(files.contains("figure-stopping_distance.svg"));
  // The default scenario has the paper's WSP without valves: speed, slip and releases per case.
  EXPECT_TRUE(files.contains("figure-vmax-full-service-patches-speed.svg"));
  EXPECT_TRUE(files.contains("figure-vmax-full-service-patches-valves.svg"));
  EXPECT_FALSE(files.contains("figure-vmax-full-service-patches-pressure.svg"));
  const std::string csv = read_text(work() / "out" / "wsp-test.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 17);
  EXPECT_NE(read_text(work() / "out" / "report.html").find("id=\"120kmh-emergency-low\""), std::string::npos);
}

TEST_F(WspTestCommand, AnUnknownProgrammeOrAMisspeltKeyIsRefusedBeforeAnyRun) {
  const CommandResult missing = labrador("wsp-test --criteria en15959 -o out");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("en15959"), std::string::npos) << missing.err;
  const fs::path bad = scenario("bad.toml", "[programme]\nrun = 3\n");
  const CommandResult typo = labrador("wsp-test --criteria " + quoted(bad.string()) + " -o out");
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.err.find("bad.toml:2"), std::string::npos) << typo.err;
  EXPECT_NE(typo.err.find("run"), std::string::npos) << typo.err;
  EXPECT_FALSE(fs::exists(work() / "out"));
}

}  // namespace
}  // namespace labrador::cli_test
