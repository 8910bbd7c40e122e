// `labrador run` with several scenarios runs them on all cores, one output
// directory each, with results identical to running them one at a time.
#include "cli/cli_support.hpp"

#include "io/embedded_files.hpp"

namespace labrador::cli_test {
namespace {

class ParallelRuns : public CliTest {
 protected:
  // Four library scenarios copied into in/ (a directory of scenarios).
  std::vector<std::string> write_library() const {
    std::vector<std::string> names;
    for (const char* name : {"class158-low-adhesion-wsp-sanding", "class158-low-adhesion-no-wsp", "class158-leaf-patch",
                             "emu4-low-adhesion-blending"}) {
      scenario(std::string(name) + ".toml",
               std::string(*io::find_embedded_file("library/" + std::string(name) + ".toml")));
      names.emplace_back(name);
    }
    return names;
  }
};

// summary.json without its "source" line (the file it came from).
std::string summary_without_source(const fs::path& dir) {
  std::string out;
  std::istringstream in(read_text(dir / "summary.json"));
  for (std::string line; std::getline(in, line);) {
    if (line.find("\"source\"") == std::string::npos) out += line + "\n";
  }
  return out;
}

TEST_F(ParallelRuns, ADirectoryRunsOnTwoThreadsExactlyAsOneAtATime) {
  const std::vector<std::string> names = write_library();
  const CommandResult batch = labrador("run " + quoted(in().string()) + " -o batch -j 2");
  ASSERT_EQ(batch.exit_code, 0) << batch.err;
  EXPECT_NE(batch.err.find("[4/4] runs finished"), std::string::npos) << batch.err;  // the progress line

  for (const std::string& name : names) {
    const CommandResult single =
        labrador("run " + quoted((in() / (name + ".toml")).string()) + " -o single/" + name + " -q");
    ASSERT_EQ(single.exit_code, 0) << single.err;
    const fs::path a = work() / "batch" / name;
    const fs::path b = work() / "single" / name;
    ASSERT_EQ(entries(a), (std::set<std::string>{".labrador-manifest", "events.csv", "scenario.resolved.toml",
                                                 "summary.json", "timeseries.csv"}));
    EXPECT_EQ(read_text(a / "timeseries.csv"), read_text(b / "timeseries.csv")) << name;
    EXPECT_EQ(read_text(a / "events.csv"), read_text(b / "events.csv")) << name;
    EXPECT_EQ(summary_without_source(a), summary_without_source(b)) << name;
  }
}

TEST_F(ParallelRuns, SeveralFilesGiveOneDirectoryEachAndABadOneStopsThemAllBeforeRunning) {
  write_library();
  const std::string good = quoted((in() / "class158-leaf-patch.toml").string());
  const fs::path bad = scenario("bad.toml", "name = \"bad\"\n[environment]\ninitial_sped = \"90 mph\"\n");
  const CommandResult r = labrador("run " + good + " " + quoted(bad.string()) + " -o out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("initial_sped"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work() / "out" / "class158-leaf-patch"));  // nothing ran

  const std::string other = quoted((in() / "class158-low-adhesion-no-wsp.toml").string());
  const CommandResult ok = labrador("run " + good + " " + other + " -o out -q");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(work() / "out" / "class158-leaf-patch" / "summary.json"));
  EXPECT_TRUE(fs::exists(work() / "out" / "class158-low-adhesion-no-wsp" / "summary.json"));
  // A second batch into the same place is refused without --force.
  EXPECT_EQ(labrador("run " + good + " " + other + " -o out -q").exit_code, 2);
}

}  // namespace
}  // namespace labrador::cli_test
