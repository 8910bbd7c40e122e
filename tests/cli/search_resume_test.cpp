// Optimisation and calibration studies through the real executable: the
// progress line on a terminal, Ctrl-C keeping the history (exit 130) and
// --resume ending with the files an uninterrupted study writes.
#include "cli/cli_support.hpp"

#include <map>

namespace labrador::cli_test {
namespace {

class SearchResume : public CliTest {
 protected:
  // NSGA-II on the ideal stop: 8 × (15 + 1) = 128 evaluations, long enough to interrupt.
  fs::path front_study() const {
    return scenario("front.toml", R"(
base = "validation/ideal-stop"
kind = "optimisation"
population = 8
generations = 15
seed = 5
[[vary]]
key = "environment.initial_speed"
unit = "m/s"
min = 10
max = 40
[[vary]]
key = "environment.brake_demand.demand"
unit = "%g"
min = 5
max = 9
[[objective]]
measure = "stopping_distance_m"
[[objective]]
measure = "stopping_time_s"
sense = "maximise"
)");
  }

  // Every file of a directory but the manifest (its times differ), with its bytes.
  static std::map<std::string, std::string> files_of(const fs::path& dir) {
    std::map<std::string, std::string> out;
    for (const std::string& name : entries(dir)) {
      if (name != ".labrador-manifest") out[name] = read_text(dir / name);
    }
    return out;
  }

  // Starts `study` on a terminal, waits for `shown` in its progress line and
  // sends Ctrl-C: it must exit 130 and name the command that resumes it.
  void interrupt_after(const fs::path& study, const std::string& shown) const {
    Pty pty;
    ASSERT_GE(pty.terminal, 0) << "no pseudo-terminal";
    const pid_t pid = start_labrador({"study", study.string(), "-j", "2", "-o", "part"}, pty.terminal);
    const std::string text = pty.read_for(std::chrono::seconds(60), shown);
    ASSERT_NE(text.find(shown), std::string::npos) << text;
    EXPECT_NE(text.find("s left"), std::string::npos) << text;  // io::batch_progress_line
    ASSERT_EQ(interrupt(pid), 130);
    const std::string told = pty.read_for(std::chrono::seconds(2), "--resume -o part");
    EXPECT_NE(told.find("evaluations finished, kept in part with the best so far"), std::string::npos) << told;
    EXPECT_NE(told.find("--resume -o part"), std::string::npos) << told;
  }
};

TEST_F(SearchResume, CtrlCKeepsTheHistoryAndResumeGivesTheUninterruptedOptimisation) {
  const fs::path study = front_study();
  ASSERT_NO_FATAL_FAILURE(interrupt_after(study, "/128] runs"));
  EXPECT_EQ(entries(work() / "part"),
            (std::set<std::string>{".labrador-manifest", "INCOMPLETE", "best_so_far.csv", "best_so_far.toml",
                                   "evaluations.csv", "runs.csv", "study.resolved.toml"}));
  const std::size_t kept = lines_with(read_text(work() / "part" / "runs.csv"), ",standstill,").size();
  EXPECT_GE(kept, 1u);
  EXPECT_LT(kept, 128u);
  EXPECT_EQ(read_text(work() / "part" / "INCOMPLETE").rfind(std::to_string(kept) + " evaluations finished", 0), 0u);
  // The best so far runs as it is.
  EXPECT_EQ(labrador("run part/best_so_far.toml -q -o b").exit_code, 0);

  const CommandResult resumed = labrador("study " + quoted(study.string()) + " --resume -j 1 -o part");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("128 evaluations"), std::string::npos) << resumed.out;
  ASSERT_EQ(labrador("study " + quoted(study.string()) + " -q -j 2 -o fresh").exit_code, 0);
  EXPECT_EQ(files_of(work() / "part"), files_of(work() / "fresh"));
  EXPECT_FALSE(fs::exists(work() / "part" / "INCOMPLETE"));
}

TEST_F(SearchResume, ResumeOfAChangedOptimisationIsRefused) {
  const fs::path study = front_study();
  ASSERT_NO_FATAL_FAILURE(interrupt_after(study, "/128] runs"));
  std::string text = read_text(study);
  text.replace(text.find("seed = 5"), 8, "seed = 6");
  write_text(study, text);
  const CommandResult r = labrador("study " + quoted(study.string()) + " --resume -o part");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("part/study.resolved.toml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("differs from the study being resumed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(work() / "part" / "INCOMPLETE"));  // left as it was
}

// The shipped calibration, a copy of it with its measured run beside it.
TEST_F(SearchResume, CtrlCKeepsTheFitsRunsAndResumeGivesTheUninterruptedCalibration) {
  const fs::path shipped = fs::path(LABRADOR_SOURCE_DIR) / "scenarios" / "studies";
  fs::copy_file(shipped / "measured-run.csv", in() / "measured-run.csv");
  // More iterations than it needs: the budget of the progress line, 1 + 30 × 3 + 3.
  const fs::path study = scenario("fit.toml", read_text(shipped / "calibration-mu0.toml"));
  ASSERT_NO_FATAL_FAILURE(interrupt_after(study, "/94] runs"));
  EXPECT_EQ(entries(work() / "part"),
            (std::set<std::string>{".labrador-manifest", "INCOMPLETE", "best_so_far.toml", "evaluated_traces.csv",
                                   "evaluations.csv", "study.resolved.toml"}));
  const CommandResult resumed = labrador("study " + quoted(study.string()) + " --resume -j 1 -o part");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  ASSERT_EQ(labrador("study " + quoted(study.string()) + " -q -j 2 -o fresh").exit_code, 0);
  EXPECT_EQ(files_of(work() / "part"), files_of(work() / "fresh"));
  EXPECT_NE(read_text(work() / "part" / "fit.csv").find("environment.adhesion[1].mu0,,0.12,0.07"), std::string::npos);
}

}  // namespace
}  // namespace labrador::cli_test
