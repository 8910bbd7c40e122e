// tests/cli/output_directory_test.cpp — what `--force` may replace, and that
// no file is lost, through the real command line (io/output_directory.hpp):
// a directory labrador did not write is refused and kept, a failed run keeps
// the old results, a run killed at any moment leaves the old or the new
// results complete, and the next run cleans what a killed one left.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>

#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

constexpr const char* manifest = ".labrador-manifest";

// Every file of `dir` with its contents, for "left exactly as it was".
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const std::string& name : entries(dir)) files[name] = read_text(dir / name);
  return files;
}

// The scenario a complete results directory holds, or "" when it is not
// complete: exactly the files its manifest lists, each of the listed size.
std::string complete_results(const fs::path& dir) {
  std::set<std::string> listed{manifest};
  std::istringstream in(read_text(dir / manifest));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line.front() == '#') continue;
    std::istringstream fields(line);
    std::uintmax_t size = 0;
    long long mtime = 0;
    std::string name;
    fields >> size >> mtime >> name;
    std::error_code ec;
    if (fs::file_size(dir / name, ec) != size || ec) return "";
    listed.insert(name);
  }
  if (entries(dir) != listed || listed.size() != 5) return "";
  return nlohmann::json::parse(read_text(dir / "summary.json"))["scenario"].get<std::string>();
}

// The PID of a process that has exited.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

using OutputDirectory = CliTest;

TEST_F(OutputDirectory, ForceRefusesADirectoryHoldingAFileLabradorDidNotWrite) {
  ASSERT_EQ(labrador("run -q -o out").exit_code, 0);
  write_text(work() / "out" / "notes.txt", "my notes\n");
  const auto before = snapshot(work() / "out");
  const CommandResult r = labrador("run -q --force -o out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("out holds notes.txt, which labrador did not write"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(work() / "out"), before);
  EXPECT_EQ(entries(work()), std::set<std::string>{"out"}) << "no temporary directory may be left";
}

TEST_F(OutputDirectory, ForceRefusesADirectoryWithoutAManifest) {
  fs::create_directories(work() / "out" / "nested");
  write_text(work() / "out" / "summary.json", "{}\n");
  const CommandResult r = labrador("run -q --force -o out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nested, which labrador did not write"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("summary.json, which labrador did not write"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(work() / "out" / "summary.json"), "{}\n");
}

TEST_F(OutputDirectory, ForceRefusesAFileChangedSinceLabradorWroteIt) {
  ASSERT_EQ(labrador("run -q -o out").exit_code, 0);
  write_text(work() / "out" / "scenario.resolved.toml", "name = \"edited by hand\"\n");
  const CommandResult r = labrador("run -q --force -o out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("scenario.resolved.toml, changed since labrador wrote it"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(work() / "out" / "scenario.resolved.toml"), "name = \"edited by hand\"\n");
}

TEST_F(OutputDirectory, TheScenarioFileInTheOutputDirectoryIsNeverDeleted) {
  const std::string text =
      "name = \"here\"\n[train]\npreset = \"class153\"\n[environment]\ninitial_speed = \"20 mph\"\n";
  fs::create_directories(work() / "study");
  write_text(work() / "study" / "here.toml", text);
  const CommandResult r = labrador("run -q study/here.toml -o study --force");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("here.toml, which labrador did not write"), std::string::npos) << r.err;
  EXPECT_EQ(entries(work() / "study"), std::set<std::string>{"here.toml"});
  EXPECT_EQ(read_text(work() / "study" / "here.toml"), text);

  // Nor when it was copied into a directory that labrador wrote.
  ASSERT_EQ(labrador("run -q -o results").exit_code, 0);
  write_text(work() / "results" / "here.toml", text);
  EXPECT_EQ(labrador("run -q results/here.toml -o results --force").exit_code, 2);
  EXPECT_EQ(read_text(work() / "results" / "here.toml"), text);
}

TEST_F(OutputDirectory, ValidateFollowsTheSameRules) {
  fs::create_directories(work() / "report");
  write_text(work() / "report" / "notes.txt", "my notes\n");
  const CommandResult r = labrador("validate -q -o report --force");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("report holds notes.txt, which labrador did not write"), std::string::npos) << r.err;
  EXPECT_EQ(entries(work() / "report"), std::set<std::string>{"notes.txt"});
}

TEST_F(OutputDirectory, AFailedRunWritesNothingAndKeepsTheOldResults) {
  ASSERT_EQ(labrador("run -q -o out").exit_code, 0);
  const auto before = snapshot(work() / "out");
  const CommandResult r = labrador_with_non_finite_runs("run -q --force -o out");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("non-finite"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(work() / "out"), before);

  const CommandResult fresh = labrador_with_non_finite_runs("run -q -o new");
  EXPECT_EQ(fresh.exit_code, 3) << fresh.err;
  EXPECT_EQ(entries(work()), std::set<std::string>{"out"}) << "no directory or temporary may be left";
}

// The fault is the test build's alone: the shipped labrador has no
// environment variable that changes a run.
TEST_F(OutputDirectory, TheShippedLabradorHasNoFaultToInject) {
  const CommandResult r = labrador("run -q -o out", "LABRADOR_TEST_NON_FINITE=1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(work() / "out" / "summary.json"));
}

TEST_F(OutputDirectory, AFailedRunAmongSeveralWritesNothingForThatRun) {
  scenario("a.toml", "name = \"a\"\n[train]\npreset = \"class153\"\n[environment]\ninitial_speed = \"20 mph\"\n");
  scenario("b.toml", "name = \"b\"\n[train]\npreset = \"class153\"\n[environment]\ninitial_speed = \"30 mph\"\n");
  const CommandResult r = labrador_with_non_finite_runs("run -q " + quoted(in().string()) + " -o batch");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(entries(work() / "batch").empty());
}

// A full disk, as a file-size limit (ulimit -f; SIGXFSZ ignored, so write()
// fails with EFBIG as on ENOSPC): the message gives the file and the reason,
// never the temporary path, and nothing is left.
TEST_F(OutputDirectory, AWriteThatFailsNamesTheFileAndTheReason) {
  const CommandResult r = labrador("run -q -o out", "ulimit -f 64 && trap '' XFSZ &&");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot write " + (work() / "out").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(std::strerror(EFBIG)), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(".labrador"), std::string::npos) << "a temporary path the user never sees:\n" << r.err;
  EXPECT_TRUE(entries(work()).empty()) << "no directory or temporary may be left";
}

TEST_F(OutputDirectory, LeftoversOfDeadProcessesAreCleanedAndLiveOnesKept) {
  const std::string dead = std::to_string(dead_pid());
  const std::string live = std::to_string(::getpid());
  // A half-written temporary of a killed run (no manifest).
  fs::create_directories(work() / (".out.labrador-tmp-" + dead + "-0"));
  write_text(work() / (".out.labrador-tmp-" + dead + "-0") / "timeseries.csv", "time [s]\n0");
  // The temporary of a run still going.
  fs::create_directories(work() / (".out.labrador-tmp-" + live + "-0"));
  // A directory the user named like a leftover, but not one.
  fs::create_directories(work() / ".out.labrador-tmp-mine");
  // Old results that a killed run swapped out, holding a file that arrived meanwhile.
  ASSERT_EQ(labrador("run -q -o swapped").exit_code, 0);
  write_text(work() / "swapped" / "late.txt", "arrived during the swap\n");
  fs::rename(work() / "swapped", work() / (".out.labrador-tmp-" + dead + "-1"));

  const CommandResult r = labrador("run -q -o out");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(work()),
            (std::set<std::string>{"out", "out.kept-1", ".out.labrador-tmp-" + live + "-0", ".out.labrador-tmp-mine"}));
  EXPECT_EQ(entries(work() / "out.kept-1"), (std::set<std::string>{manifest, "late.txt"}));
  EXPECT_NE(r.err.find("kept"), std::string::npos) << r.err;
}

TEST_F(OutputDirectory, OldResultsSetAsideByAKilledFallbackReplacementAreRestored) {
  // Without RENAME_EXCHANGE the old directory is renamed aside before the new
  // one is renamed in; a kill between the two leaves it aside and no target.
  ASSERT_EQ(labrador("run -q -o out").exit_code, 0);
  const auto before = snapshot(work() / "out");
  fs::rename(work() / "out", work() / (".out.labrador-old-" + std::to_string(dead_pid()) + "-0"));
  ASSERT_EQ(labrador("run -q -o other").exit_code, 0);
  EXPECT_EQ(entries(work()), (std::set<std::string>{"out", "other"}));
  EXPECT_EQ(snapshot(work() / "out"), before);
}

// Starts `labrador <args>` in `cwd` with its output discarded.
pid_t spawn(const fs::path& exe, const fs::path& cwd, const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(cwd.c_str()) != 0) ::_exit(127);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

TEST_F(OutputDirectory, ARunKilledAtAnyMomentLeavesTheOldOrTheNewResultsComplete) {
  // Two scenarios with large time series (every step recorded), so that
  // writing the new results and removing the old ones take a while.
  const std::string body = "[train]\npreset = \"class158-tare\"\n[simulation]\noutput_interval = \"5 ms\"\n";
  const fs::path a = scenario("a.toml", "name = \"A\"\n" + body);
  const fs::path b = scenario("b.toml", "name = \"B\"\n" + body);
  ASSERT_EQ(labrador("run -q " + quoted(a.string()) + " -o out").exit_code, 0);
  ASSERT_EQ(complete_results(work() / "out"), "A");

  // How long a whole replacement takes, to spread the kills over it.
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(labrador("run -q " + quoted(b.string()) + " -o out --force").exit_code, 0);
  const auto whole = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start);

  std::mt19937 random(12345);
  std::uniform_int_distribution<long long> delay(0, whole.count());
  int killed_during_run = 0;
  for (int i = 0; i < 16; ++i) {
    const std::string there = complete_results(work() / "out");
    ASSERT_TRUE(there == "A" || there == "B") << "iteration " << i;
    const fs::path next = there == "A" ? b : a;
    const pid_t pid = spawn(exe_, work(), {"run", "-q", next.string(), "-o", "out", "--force"});
    std::this_thread::sleep_for(std::chrono::microseconds(delay(random)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (WIFSIGNALED(status)) ++killed_during_run;
    const std::string after = complete_results(work() / "out");
    EXPECT_TRUE(after == "A" || after == "B") << "iteration " << i << ": a mix of old and new results";
    for (const std::string& name : entries(work())) {
      EXPECT_TRUE(name == "out" || name.rfind(".out.labrador-", 0) == 0) << name;
    }
  }
  EXPECT_GT(killed_during_run, 0) << "no run was killed: the test checked nothing";

  // The next run cleans whatever the killed ones left.
  ASSERT_EQ(labrador("run -q " + quoted(a.string()) + " -o out --force").exit_code, 0);
  EXPECT_EQ(complete_results(work() / "out"), "A");
  EXPECT_EQ(entries(work()), std::set<std::string>{"out"});
}

}  // namespace
}  // namespace labrador::cli_test
