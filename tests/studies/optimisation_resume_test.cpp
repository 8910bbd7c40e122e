// Stopping a search and resuming it: stopped after K evaluations, written,
// read back and run again, an optimisation or calibration writes the very
// files an uninterrupted one writes, whatever the threads of either.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <unistd.h>

#include "io/input_error.hpp"
#include "studies/calibration.hpp"
#include "studies/optimisation.hpp"

namespace labrador::studies {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed after it.
class SearchResume : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ = fs::temp_directory_path() / ("labrador-search-resume-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  [[nodiscard]] fs::path dir(const std::string& name) const { return root_ / name; }

 private:
  fs::path root_;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file of a directory, by name, with its bytes (the manifest, whose times differ, left out).
std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.path().filename() != ".labrador-manifest") out[e.path().filename().string()] = read_text(e.path());
  }
  return out;
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// A control that requests a stop once `k` evaluations have finished.
struct StopAfter {
  explicit StopAfter(std::size_t k) {
    control.stop = source.get_token();
    control.done = [this, k](std::size_t n) {
      if (n >= k) source.request_stop();
    };
  }
  std::stop_source source;
  SearchControl control;
};

constexpr std::string_view trade_off = R"(
base = "validation/ideal-stop"
kind = "optimisation"
population = 8
generations = 4
seed = 11
[[vary]]
key = "environment.initial_speed"
unit = "m/s"
min = 15
max = 35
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
[[constraint]]
measure = "stopping_time_s"
max = 60
)";

constexpr std::string_view single = R"(
base = "validation/ideal-stop"
kind = "optimisation"
max_evaluations = 24
[[vary]]
key = "environment.initial_speed"
unit = "m/s"
min = 10
max = 40
[[objective]]
measure = "stopping_distance_m"
target = 400
)";

// Stopped after `k` evaluations on `threads`, resumed on `resumed_threads`:
// the resumed directory is the uninterrupted one, file for file.
void expect_resume_gives_uninterrupted(const fs::path& part, const fs::path& full, std::string_view toml, std::size_t k,
                                       unsigned threads, unsigned resumed_threads) {
  const StudySpec spec = read_study_text(std::string(toml), "study.toml");
  const BaseScenario base = find_base_scenario(spec.base, ".");
  StopAfter stop(k);
  const OptimisationResult stopped = optimise(spec, base, threads, stop.control);
  ASSERT_FALSE(stopped.complete);
  ASSERT_GE(stopped.x.size(), k);
  ASSERT_LT(stopped.x.size(), evaluation_budget(spec));
  write_optimisation(part, false, spec, base, stopped, "labrador study study.toml --resume -o part");
  EXPECT_EQ(read_text(part / "INCOMPLETE"),
            std::to_string(stopped.x.size()) +
                " evaluations finished, the best so far in best_so_far.toml; to go on with the search (the "
                "evaluations above are not run again):\nlabrador study study.toml --resume -o part\n");
  EXPECT_TRUE(fs::exists(part / "best_so_far.toml"));
  EXPECT_FALSE(fs::exists(part / "best.toml"));  // only once the search has ended

  const SavedRuns saved = read_saved_evaluations(part, spec, base);
  EXPECT_EQ(saved.size(), stopped.x.size());
  const OptimisationResult resumed = optimise(spec, base, resumed_threads, {}, saved);
  EXPECT_TRUE(resumed.complete);
  write_optimisation(part, true, spec, base, resumed);
  write_optimisation(full, false, spec, base, optimise(spec, base, threads));
  EXPECT_EQ(files_of(part), files_of(full));
}

TEST_F(SearchResume, NsgaIIStoppedMidGenerationResumesToTheUninterruptedFront) {
  // 12: the second generation half run (population 8), on two threads; resumed on one.
  expect_resume_gives_uninterrupted(dir("part"), dir("full"), trade_off, 12, 2, 1);
  EXPECT_TRUE(fs::exists(dir("full") / "pareto.csv"));
}

TEST_F(SearchResume, DirectStoppedResumesToTheUninterruptedBest) {
  expect_resume_gives_uninterrupted(dir("part"), dir("full"), single, 7, 1, 2);
}

// What --resume answers comes from the saved history, not from new runs: a
// saved measure altered by hand is what the resumed history holds.
TEST_F(SearchResume, SavedEvaluationsAreAnsweredNotRunAgain) {
  const StudySpec spec = read_study_text(std::string(single), "study.toml");
  const BaseScenario base = find_base_scenario(spec.base, ".");
  StopAfter stop(5);
  write_optimisation(dir("part"), false, spec, base, optimise(spec, base, 1, stop.control));
  const OptimisationResult full = optimise(spec, base, 1);
  const auto at = static_cast<std::size_t>(
      std::find(full.runs.measures.begin(), full.runs.measures.end(), "stopping_time_s") - full.runs.measures.begin());
  // runs.csv's second line: run, the key, end, then the measures.
  std::string runs = read_text(dir("part") / "runs.csv");
  std::size_t cell = runs.find('\n');
  for (std::size_t k = 0; k < 3 + at; ++k) cell = runs.find(',', cell + 1);
  runs.replace(cell + 1, runs.find(',', cell + 1) - cell - 1, "12345");
  write_text(dir("part") / "runs.csv", runs);
  const OptimisationResult resumed = optimise(spec, base, 1, {}, read_saved_evaluations(dir("part"), spec, base));
  EXPECT_EQ(resumed.runs.row(0)[at], 12345.0);
  EXPECT_EQ(resumed.x, full.x);  // stopping time is no objective: the search is the same
}

TEST_F(SearchResume, StoppedBeforeAnyEvaluationKeepsAnEmptyHistory) {
  const StudySpec spec = read_study_text(std::string(single), "study.toml");
  const BaseScenario base = find_base_scenario(spec.base, ".");
  std::stop_source source;
  source.request_stop();
  const OptimisationResult r = optimise(spec, base, 2, {source.get_token(), {}});
  EXPECT_FALSE(r.complete);
  EXPECT_TRUE(r.x.empty());
  write_optimisation(dir("part"), false, spec, base, r, "resume");
  EXPECT_FALSE(fs::exists(dir("part") / "best_so_far.toml"));
  EXPECT_EQ(read_saved_evaluations(dir("part"), spec, base).size(), 0u);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(SearchResume, AnotherStudysOrAnAlteredHistoryIsRefused) {
  const StudySpec spec = read_study_text(std::string(single), "study.toml");
  const BaseScenario base = find_base_scenario(spec.base, ".");
  StopAfter stop(4);
  write_optimisation(dir("part"), false, spec, base, optimise(spec, base, 1, stop.control), "resume");
  std::string changed(single);
  changed.replace(changed.find("target = 400"), 12, "target = 401");
  const StudySpec other = read_study_text(changed, "study.toml");
  const std::string refused = error_of([&] { read_saved_evaluations(dir("part"), other, base); });
  EXPECT_NE(refused.find("study.resolved.toml"), std::string::npos) << refused;
  EXPECT_NE(refused.find("differs from the study being resumed"), std::string::npos) << refused;

  // A key's value in evaluations.csv no longer the one runs.csv ran.
  std::string evaluations = read_text(dir("part") / "evaluations.csv");
  const std::size_t row = evaluations.find("\n2,") + 3;
  evaluations.insert(row, "1");
  write_text(dir("part") / "evaluations.csv", evaluations);
  const std::string altered = error_of([&] { read_saved_evaluations(dir("part"), spec, base); });
  EXPECT_NE(altered.find("runs.csv:3"), std::string::npos) << altered;
  EXPECT_NE(altered.find("inputs differ from the study's run 2"), std::string::npos) << altered;
}

// The shipped calibration, stopped mid-iteration on two threads and resumed on one.
TEST_F(SearchResume, CalibrationStoppedResumesToTheUninterruptedFit) {
  const fs::path study = fs::path(LABRADOR_SOURCE_DIR) / "scenarios" / "studies" / "calibration-mu0.toml";
  const StudySpec spec = read_study_file(study);
  const BaseScenario base = find_base_scenario(spec.base, study.parent_path());
  const MeasuredRun measured = read_measured_run(study.parent_path() / spec.calibration.measured, spec.calibration);
  StopAfter stop(8);
  const CalibrationResult stopped = calibrate(spec, base, measured, 2, stop.control);
  ASSERT_FALSE(stopped.complete);
  ASSERT_GE(stopped.evaluated.size(), 8u);
  write_calibration(dir("part"), false, spec, base, stopped, "resume");
  EXPECT_TRUE(fs::exists(dir("part") / "INCOMPLETE"));
  EXPECT_TRUE(fs::exists(dir("part") / "best_so_far.toml"));
  EXPECT_FALSE(fs::exists(dir("part") / "fit.csv"));

  const SavedTraces saved = read_saved_traces(dir("part"), spec, base, measured);
  EXPECT_EQ(saved.size(), stopped.evaluated.size());
  const CalibrationResult resumed = calibrate(spec, base, measured, 1, {}, saved);
  ASSERT_TRUE(resumed.complete);
  EXPECT_NEAR(resumed.fitted[0], 0.07, 0.005);
  write_calibration(dir("part"), true, spec, base, resumed);
  write_calibration(dir("full"), false, spec, base, calibrate(spec, base, measured, 2));
  EXPECT_EQ(files_of(dir("part")), files_of(dir("full")));

  // The saved traces must be at the measured run's times.
  MeasuredRun shifted = measured;
  shifted.time.back() += 0.5;
  const std::string refused = error_of([&] { read_saved_traces(dir("part"), spec, base, shifted); });
  EXPECT_NE(refused.find("evaluated_traces.csv"), std::string::npos) << refused;
  EXPECT_NE(refused.find("at the measured run's times"), std::string::npos) << refused;
}

}  // namespace
}  // namespace labrador::studies
