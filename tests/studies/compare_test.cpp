// Compare studies: common random numbers, identity on any number of
// threads, and the refusals of a study file, all before any run.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stop_token>

#include "io/input_error.hpp"
#include "studies/compare.hpp"
#include "studies/study_run.hpp"
#include "studies/study_spec.hpp"

namespace labrador::studies {
namespace {

// The validation's ideal stop (cheap): its speed and brake rate drawn.
constexpr std::string_view study = R"(
base = "validation/ideal-stop"
kind = "compare"
samples = 6
seed = 7
latin_hypercube = true
overrun_limit = "420 m"
[[configuration]]
name = "as built"
[[configuration]]
name = "faster"
baseline = true
set = { "environment.initial_speed" = "65 mph" }
[[configuration]]
name = "slower"
set = { "environment.initial_speed" = "55 mph" }
[[model_variant]]
name = "short step"
set = { "simulation.time_step" = 0.002 }
[[model_variant]]
name = "long step"
set = { "simulation.time_step" = 0.01 }
[[vary]]
key = "environment.initial_position"
distribution = "uniform"
low = 0
high = 100
unit = "m"
)";

std::string error_of(const std::string& toml) {
  try {
    const StudySpec s = read_study_text(toml, "compare.toml");
    check_compare_study(s, find_base_scenario(s.base, "."));
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

// study with `from` replaced by `to`.
std::string edited(std::string_view from, std::string_view to) {
  std::string s(study);
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

std::vector<std::vector<std::string>> csv_rows(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
    rows.push_back(std::move(cells));
  }
  return rows;
}

TEST(CompareStudy, EveryConfigurationAndVariantSeesTheSameDraws) {
  const StudySpec s = read_study_text(study, "compare.toml");
  EXPECT_EQ(s.baseline, 1u);
  const StudyResults r = run_study(s, find_base_scenario(s.base, "."), 2);
  // In memory, per run: the stopping distance and the compared means only (runs.csv has every measure).
  EXPECT_EQ(r.values.size(), r.size() * (1 + std::size(compared_measures)));
  EXPECT_EQ(r.inputs.size(), 6u) << "the varied values once per draw";
  const auto rows = csv_rows(runs_csv(s, r));
  ASSERT_EQ(rows.size(), 1 + 6 * 3 * 2u);
  EXPECT_EQ(
      std::vector<std::string>(rows[0].begin(), rows[0].begin() + 5),
      (std::vector<std::string>{"run", "configuration", "model_variant", "draw", "environment.initial_position"}));
  std::vector<std::string> positions;  // per draw
  std::size_t configurations_seen = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::size_t draw = std::stoul(rows[i][3]);
    if (positions.size() < draw) positions.push_back(rows[i][4]);
    EXPECT_EQ(rows[i][4], positions[draw - 1]) << "run " << rows[i][0] << " of draw " << draw;
    configurations_seen += rows[i][1] == "slower" && rows[i][2] == "long step";
  }
  EXPECT_EQ(configurations_seen, 6u);
  // The draws differ from each other: the conditions vary.
  std::sort(positions.begin(), positions.end());
  EXPECT_EQ(std::unique(positions.begin(), positions.end()), positions.end());
}

TEST(CompareStudy, ComparisonIsPairedAndTheSameOnAnyNumberOfThreads) {
  const StudySpec s = read_study_text(study, "compare.toml");
  const BaseScenario base = find_base_scenario(s.base, ".");
  const StudyResults one = run_study(s, base, 1);
  const StudyResults three = run_study(s, base, 3);
  EXPECT_EQ(runs_csv(s, one), runs_csv(s, three));
  const Comparison c = compare_configurations(s, one);
  EXPECT_EQ(comparison_csv(s, c), comparison_csv(s, compare_configurations(s, three)));
  // The ideal stop is v²/2a from wherever it starts: 55 mph stops shorter
  // than 65 mph by the same amount on every draw, so the paired interval
  // has no width to speak of and the ranking holds under both variants.
  const ComparisonRow& slower = c.row(2, 0, 3);
  EXPECT_LT(slower.mean_difference.upper, 0.0);
  EXPECT_LT(slower.mean_difference.upper - slower.mean_difference.lower, 1e-6 * -slower.mean_difference.mean);
  EXPECT_TRUE(c.ranking.robust());
  EXPECT_EQ(c.ranking.order[1], (std::vector<std::size_t>{2, 1, 0}));  // 55, 65, 90 mph
  EXPECT_NE(verdict_text(s, c).find("Robust"), std::string::npos);
  EXPECT_EQ(c.row(1, 0, 3).mean_difference.mean, 0.0) << "the baseline against itself";
}

TEST(CompareStudy, ResumedFromPartOfItsRunsWritesTheSameDirectory) {
  const StudySpec s = read_study_text(study, "compare.toml");
  const BaseScenario base = find_base_scenario(s.base, ".");
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "labrador-compare-resume-test";
  std::filesystem::remove_all(dir);
  const StudyResults whole = run_study(s, base, 2);
  // As a stop after 7 runs leaves it: runs.csv, study.resolved.toml, INCOMPLETE.
  StudyResults part = unfinished_results(s);
  std::stop_source stop;
  run_study(s, base, 1, part, stop.get_token(), [&](std::size_t finished) {
    if (finished == 7) stop.request_stop();
  });
  ASSERT_EQ(part.finished_count(), 7u);
  write_study(dir, false, s, base, part, "resume");
  StudyResults resumed = unfinished_results(s);
  read_finished_runs(dir, s, base, resumed);
  EXPECT_EQ(resumed.finished_count(), 7u);
  run_study(s, base, 3, resumed);
  EXPECT_EQ(runs_csv(s, resumed), runs_csv(s, whole));
  EXPECT_EQ(comparison_csv(s, compare_configurations(s, resumed)), comparison_csv(s, compare_configurations(s, whole)));
  // Every file of the directory, runs.h5 to the byte, as --resume writes it over the stopped one.
  const std::filesystem::path fresh = dir.string() + "-fresh";
  std::filesystem::remove_all(fresh);
  write_study(dir, true, s, base, resumed);
  write_study(fresh, false, s, base, whole);
  for (const char* name : {"runs.csv", "runs.h5", "comparison.csv", "verdict.txt", "report.html"}) {
    const auto bytes = [&](const std::filesystem::path& d) {
      std::ifstream in(d / name, std::ios::binary);
      return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_FALSE(bytes(fresh).empty()) << name;
    EXPECT_EQ(bytes(dir), bytes(fresh)) << name;
  }
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(fresh);
}

TEST(CompareStudy, RefusalsNameTheFileLineAndKey) {
  EXPECT_EQ(error_of(std::string(study)), "");
  // An unknown key in a configuration or a variant, with the nearest known one.
  const std::string unknown =
      error_of(edited("\"environment.initial_speed\" = \"55 mph\"", "\"environment.initial_sped\" = \"55 mph\""));
  EXPECT_NE(unknown.find("compare.toml:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("initial_sped"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("initial_speed"), std::string::npos) << unknown;
  const std::string variant = error_of(edited("\"simulation.time_step\" = 0.01", "\"simulation.time_stp\" = 0.01"));
  EXPECT_NE(variant.find("time_stp"), std::string::npos) << variant;
  EXPECT_NE(variant.find("long step"), std::string::npos) << variant;
  // A key of the configuration's table itself.
  EXPECT_NE(error_of(edited("name = \"slower\"", "nmae = \"slower\"")).find("'name'"), std::string::npos);
  // A configuration that sets a key also varied.
  const std::string varied =
      error_of(edited("\"environment.initial_speed\" = \"55 mph\"", "\"environment.initial_position\" = \"5 m\""));
  EXPECT_NE(varied.find("compare.toml:16"), std::string::npos) << varied;
  EXPECT_NE(varied.find("is varied"), std::string::npos) << varied;
  // Two configurations with one name, or the same settings.
  EXPECT_NE(error_of(edited("name = \"slower\"", "name = \"faster\"")).find("named that too"), std::string::npos);
  EXPECT_NE(error_of(edited("\"55 mph\"", "\"65 mph\"")).find("the same keys to the same values"), std::string::npos);
  // The same scenario written another way: 65 mph in m/s.
  const std::string same = error_of(edited("\"55 mph\"", "29.0576"));
  EXPECT_NE(same.find("resolves to the same scenario"), std::string::npos) << same;
  // A variant that changes nothing; one that sets the time step the base has.
  EXPECT_NE(error_of(edited("set = { \"simulation.time_step\" = 0.01 }", "")).find("changes something"),
            std::string::npos);
  const std::string lone = error_of(edited(R"([[model_variant]]
name = "long step"
set = { "simulation.time_step" = 0.01 })",
                                           "")
                                        .replace(std::string(study).find("0.002"), 5, "0.005"));
  EXPECT_NE(lone.find("changes the model"), std::string::npos) << lone;
  // No baseline: every configuration marked baseline = false.
  std::string none = edited("baseline = true", "baseline = false");
  for (const char* name : {"name = \"as built\"", "name = \"slower\""})
    none.replace(none.find(name), std::string(name).size(), std::string(name) + "\nbaseline = false");
  EXPECT_NE(error_of(none).find("a baseline"), std::string::npos) << error_of(none);
  // Two baselines.
  EXPECT_NE(error_of(edited("name = \"slower\"", "name = \"slower\"\nbaseline = true")).find("one baseline"),
            std::string::npos);
  EXPECT_NE(error_of(edited("[[configuration]]\nname = \"as built\"", "[[configurations]]\nname = \"as built\""))
                .find("did you mean"),
            std::string::npos);
}

}  // namespace
}  // namespace labrador::studies
