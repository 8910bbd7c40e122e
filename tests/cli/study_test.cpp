// `labrador run --set` and `labrador study` through the real executable.
#include "cli/cli_support.hpp"

#include <map>

#include <nlohmann/json.hpp>

#include "io/embedded_files.hpp"

namespace labrador::cli_test {
namespace {

class Study : public CliTest {
 protected:
  fs::path leaf_patch() const {
    return scenario("leaf.toml", std::string(*io::find_embedded_file("library/class158-leaf-patch.toml")));
  }

  // A small Monte Carlo on the leaf patch, from 40 mph to keep it quick.
  fs::path monte_carlo(int seed, int samples = 8) const {
    return scenario("mc" + std::to_string(seed) + "-" + std::to_string(samples) + ".toml", R"(
base = "leaf.toml"
kind = "monte_carlo"
samples = )" + std::to_string(samples) + R"(
seed = )" + std::to_string(seed) + R"(
overrun_limit = "200 m"
[set]
"environment.initial_speed" = "40 mph"
[[vary]]
key = "environment.adhesion[1].mu0"
distribution = "uniform"
low = 0.02
high = 0.1
[[vary]]
key = "environment.brake_demand.demand"
distribution = "choice"
values = ["notch 3", "emergency"]
weights = [3, 1]
)");
  }
};

TEST_F(Study, SetGivesBitForBitWhatTheSameChangeInTheFileGives) {
  const fs::path file = leaf_patch();
  std::string edited = read_text(file);
  edited.replace(edited.find("\"60 mph\""), 8, "\"50 mph\"");
  edited.replace(edited.find("mu0 = 0.03"), 10, "mu0 = 0.05");
  edited.replace(edited.find("{ enabled = true }"), 18, "{ enabled = false }");
  const fs::path changed = scenario("changed.toml", edited);

  const CommandResult set =
      labrador("run " + quoted(file.string()) + " -q -o set --set " + quoted("environment.initial_speed=\"50 mph\"") +
               " --set 'environment.adhesion[1].mu0=0.05' --set train.all_vehicles.wsp.enabled=false");
  ASSERT_EQ(set.exit_code, 0) << set.err;
  ASSERT_EQ(labrador("run " + quoted(changed.string()) + " -q -o file").exit_code, 0);
  ASSERT_EQ(labrador("run " + quoted(file.string()) + " -q -o plain").exit_code, 0);
  EXPECT_EQ(read_text(work() / "set" / "timeseries.csv"), read_text(work() / "file" / "timeseries.csv"));
  EXPECT_NE(read_text(work() / "set" / "timeseries.csv"), read_text(work() / "plain" / "timeseries.csv"));
}

TEST_F(Study, BadSetKeysAndValuesAreErrorsNamingTheKey) {
  const CommandResult key = labrador("run -q -o a --set environment.initial_sped=3");
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_NE(key.err.find("'environment.initial_sped': unknown key"), std::string::npos) << key.err;
  const CommandResult value = labrador("run -q -o a --set " + quoted("environment.initial_speed=\"60 parsecs\""));
  EXPECT_EQ(value.exit_code, 2);
  EXPECT_NE(value.err.find("'environment.initial_speed' = \"60 parsecs\""), std::string::npos) << value.err;
  const CommandResult index = labrador("run -q -o a --set environment.adhesion[7].mu0=0.1");
  EXPECT_EQ(index.exit_code, 2);
  EXPECT_NE(index.err.find("'environment.adhesion[7].mu0'"), std::string::npos) << index.err;
}

TEST_F(Study, MonteCarloIsBitIdenticalOnOneAndTwoThreadsAndSeedsDiffer) {
  leaf_patch();
  const fs::path study = monte_carlo(1);
  const CommandResult one = labrador("study " + quoted(study.string()) + " -q -j 1 -o one");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(labrador("study " + quoted(study.string()) + " -q -j 2 -o two").exit_code, 0);
  ASSERT_EQ(labrador("study " + quoted(monte_carlo(2).string()) + " -q -j 2 -o seed2").exit_code, 0);

  // The report's figures: the demand is not a number, so no figure against it.
  EXPECT_EQ(entries(work() / "one"),
            (std::set<std::string>{".labrador-manifest", "runs.csv", "runs.h5", "statistics.csv", "overrun.csv",
                                   "study.resolved.toml", "report.html", "figure-stopping_distance_histogram.svg",
                                   "figure-stopping_distance_cdf.svg", "figure-stopping_distance_against_1.svg",
                                   "figure-overrun_convergence.svg"}));
  const std::string report = read_text(work() / "one" / "report.html");
  EXPECT_EQ(report.find("http"), report.find("http://www.w3.org/2000/svg")) << "no link out but SVG's namespace";
  EXPECT_NE(report.find(read_text(work() / "one" / "figure-stopping_distance_cdf.svg")), std::string::npos);
  const std::string runs = read_text(work() / "one" / "runs.csv");
  EXPECT_EQ(runs, read_text(work() / "two" / "runs.csv"));
  EXPECT_EQ(read_text(work() / "one" / "statistics.csv"), read_text(work() / "two" / "statistics.csv"));
  EXPECT_NE(runs, read_text(work() / "seed2" / "runs.csv"));
  EXPECT_EQ(lines_with(runs, ",standstill,").size(), 8u) << runs;
  EXPECT_EQ(runs.rfind("run,environment.adhesion[1].mu0,environment.brake_demand.demand,end,", 0), 0u) << runs;
  EXPECT_EQ(lines_with(read_text(work() / "one" / "overrun.csv"), ",200").size(),
            1u);  // N = 8 < 10: the final row only

  // The resolved study runs to the same table.
  fs::copy_file(work() / "one" / "study.resolved.toml", in() / "resolved.toml");
  ASSERT_EQ(labrador("study " + quoted((in() / "resolved.toml").string()) + " -q -o again").exit_code, 0);
  EXPECT_EQ(runs, read_text(work() / "again" / "runs.csv"));
}

// Ctrl-C after a few runs keeps them (marked INCOMPLETE, exit 130); --resume
// runs the others and gives the table an uninterrupted study gives.
TEST_F(Study, CtrlCKeepsFinishedRunsAndResumeGivesTheUninterruptedTable) {
  leaf_patch();
  const fs::path study = monte_carlo(3, 40);
  Pty pty;
  ASSERT_GE(pty.terminal, 0) << "no pseudo-terminal";
  const pid_t pid = start_labrador({"study", study.string(), "-j", "2", "-o", "part"}, pty.terminal);
  const std::string shown = pty.read_for(std::chrono::seconds(60), "[3/40] runs");
  ASSERT_NE(shown.find("[3/40] runs"), std::string::npos) << shown;
  EXPECT_NE(shown.find("s left"), std::string::npos) << shown;  // io::batch_progress_line
  ASSERT_EQ(interrupt(pid), 130);
  EXPECT_NE(pty.read_for(std::chrono::seconds(1), "--resume").find("--resume -o part"), std::string::npos);

  EXPECT_EQ(entries(work() / "part"),
            (std::set<std::string>{".labrador-manifest", "INCOMPLETE", "runs.csv", "study.resolved.toml"}));
  const std::size_t kept = lines_with(read_text(work() / "part" / "runs.csv"), ",standstill,").size();
  EXPECT_GE(kept, 3u);
  EXPECT_LT(kept, 40u);
  EXPECT_NE(read_text(work() / "part" / "INCOMPLETE").find(std::to_string(kept) + " of 40 runs"), std::string::npos);

  const CommandResult resumed = labrador("study " + quoted(study.string()) + " --resume -j 1 -o part");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("(" + std::to_string(40 - kept) + " of them now)"), std::string::npos) << resumed.out;
  ASSERT_EQ(labrador("study " + quoted(study.string()) + " -q -j 2 -o fresh").exit_code, 0);
  EXPECT_EQ(read_text(work() / "part" / "runs.csv"), read_text(work() / "fresh" / "runs.csv"));
  EXPECT_EQ(read_text(work() / "part" / "statistics.csv"), read_text(work() / "fresh" / "statistics.csv"));
  EXPECT_FALSE(fs::exists(work() / "part" / "INCOMPLETE"));
}

TEST_F(Study, ResumeRefusesAnotherStudysDirectoryAndAlteredRows) {
  leaf_patch();
  ASSERT_EQ(labrador("study " + quoted(monte_carlo(1).string()) + " -q -o one").exit_code, 0);
  const CommandResult other = labrador("study " + quoted(monte_carlo(2).string()) + " --resume -o one");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("study.resolved.toml"), std::string::npos) << other.err;

  std::string runs = read_text(work() / "one" / "runs.csv");
  runs.replace(runs.find(",standstill,"), 12, ",stood_still,");
  write_text(work() / "one" / "runs.csv", runs);
  const CommandResult altered = labrador("study " + quoted(monte_carlo(1).string()) + " --resume -o one");
  EXPECT_EQ(altered.exit_code, 2);
  EXPECT_NE(altered.err.find("runs.csv:2"), std::string::npos) << altered.err;
  EXPECT_NE(altered.err.find("stood_still"), std::string::npos) << altered.err;
}

// A compare study's bad file is refused through the executable with its
// file:line, exit 2, before any run: no output directory is made.
TEST_F(Study, CompareRefusalsNameFileAndLineBeforeAnyRun) {
  leaf_patch();
  const std::string good = R"(base = "leaf.toml"
kind = "compare"
samples = 2
[set]
"environment.initial_speed" = "40 mph"
[[configuration]]
name = "no sander"
[[configuration]]
name = "sander"
set = { "train.sanded_axles" = [1] }
[[model_variant]]
name = "Lawton"
set = { "environment.conditioning.law" = "sand_only" }
[[model_variant]]
name = "layer"
set = { "environment.conditioning.law" = "sand_layer" }
[[vary]]
key = "environment.adhesion[1].mu0"
distribution = "uniform"
low = 0.02
high = 0.1
)";
  const auto edit = [](std::string s, const std::string& from, const std::string& to) {
    return s.replace(s.find(from), from.size(), to);
  };
  const auto edited = [&](const std::string& from, const std::string& to) { return edit(good, from, to); };
  const struct {
    std::string text, line, says;
  } cases[] = {
      {edited("train.sanded_axles", "train.sanded_axels"), "compare.toml:10", "did you mean 'sanded_axles'"},
      {edited("conditioning.law\" = \"sand_layer", "conditioning.lav\" = \"sand_layer"), "compare.toml:16",
       "did you mean"},
      {edited("train.sanded_axles\" = [1]", "environment.adhesion[1].mu0\" = 0.05"), "compare.toml:10", "is varied"},
      {edited("name = \"sander\"", "name = \"no sander\""), "compare.toml:9", "named that too"},
      {edited("set = { \"train.sanded_axles\" = [1] }", "set = {}"), "compare.toml:10", "the same keys"},
      {edited("set = { \"environment.conditioning.law\" = \"sand_layer\" }", ""), "compare.toml:14",
       "changes something"},
      {edit(edited("name = \"no sander\"", "name = \"no sander\"\nbaseline = false"), "name = \"sander\"",
            "name = \"sander\"\nbaseline = false"),
       "compare.toml:", "a baseline"},
      {edited("samples = 2", "samples = 300000"), "compare.toml:3", "runs"},
  };
  for (const auto& c : cases) {
    fs::remove(in() / "compare.toml");
    const fs::path study = scenario("compare.toml", c.text);
    const CommandResult r = labrador("study " + quoted(study.string()) + " -q -o out");
    EXPECT_EQ(r.exit_code, 2) << c.text << r.err;
    EXPECT_NE(r.err.find(c.line), std::string::npos) << c.line << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.says << "\n" << r.err;
    EXPECT_FALSE(fs::exists(work() / "out")) << "no run before the refusal\n" << c.text;
  }
}

// A configuration may set a key a model variant sets: its own value runs
// there, and the verdict names the cell.
TEST_F(Study, ConfigurationKeepsItsOwnValueOfAVariantsKey) {
  leaf_patch();
  const fs::path study = scenario("compare.toml", R"(base = "leaf.toml"
kind = "compare"
samples = 3
[set]
"environment.initial_speed" = "40 mph"
"train.sanded_axles" = [1]
[[configuration]]
name = "on request"
[[configuration]]
name = "continuous"
set = { "train.all_vehicles.sander.control" = "continuous" }
[[model_variant]]
name = "GM/RT2461"
set = { "train.all_vehicles.sander.control" = "gm_rt2461" }
[[model_variant]]
name = "paper"
set = { "train.all_vehicles.sander.control" = "wsp" }
[[vary]]
key = "environment.adhesion[1].mu0"
distribution = "uniform"
low = 0.02
high = 0.06
)");
  const CommandResult r = labrador("study " + quoted(study.string()) + " -q -o out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string verdict = read_text(work() / "out" / "verdict.txt");
  EXPECT_NE(verdict.find("continuous under 'GM/RT2461': train.all_vehicles.sander.control"), std::string::npos)
      << verdict;
  EXPECT_NE(verdict.find("continuous under 'paper': train.all_vehicles.sander.control"), std::string::npos) << verdict;
  EXPECT_EQ(verdict.find("on request under"), std::string::npos) << verdict;
  // Continuous sanding sands alike under both variants: the same stops, draw by draw.
  std::map<std::string, std::string> under;  // "variant,draw" → the row from the varied value on
  for (const std::string& line : lines_with(read_text(work() / "out" / "runs.csv"), ",continuous,")) {
    std::vector<std::size_t> commas;
    for (std::size_t at = line.find(','); commas.size() < 4; at = line.find(',', at + 1)) commas.push_back(at);
    under[line.substr(commas[1] + 1, commas[3] - commas[1] - 1)] = line.substr(commas[3]);
  }
  ASSERT_EQ(under.size(), 6u);
  for (const char* draw : {"1", "2", "3"})
    EXPECT_EQ(under[std::string("GM/RT2461,") + draw], under[std::string("paper,") + draw]) << draw;
}

TEST_F(Study, GridRunsTheProductAndWritesAStatisticsRowPerMeasure) {
  leaf_patch();
  const fs::path study = scenario("grid.toml", R"(
base = "leaf.toml"
kind = "grid"
[set]
"environment.initial_speed" = "30 mph"
[[vary]]
key = "environment.adhesion[1].mu0"
values = [0.02, 0.08]
[[vary]]
key = "train.all_vehicles.wsp.enabled"
values = [true, false]
)");
  const CommandResult r = labrador("study " + quoted(study.string()) + " -o grid");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("4 runs"), std::string::npos) << r.out;
  const std::string runs = read_text(work() / "grid" / "runs.csv");
  EXPECT_EQ(lines_with(runs, "0.02,true,").size(), 1u) << runs;
  EXPECT_EQ(lines_with(runs, "0.08,false,").size(), 1u) << runs;
  const std::string stats = read_text(work() / "grid" / "statistics.csv");
  EXPECT_EQ(stats.rfind("measure,count,mean,standard_deviation,p5,p50,p95,p99\n", 0), 0u);
  EXPECT_EQ(lines_with(stats, "stopping_distance_m,4,").size(), 1u) << stats;
  EXPECT_FALSE(fs::exists(work() / "grid" / "overrun.csv"));
}

TEST_F(Study, ABadStudyFileIsAnErrorNamingTheKey) {
  const fs::path study =
      scenario("bad.toml", "base = \"default\"\nkind = \"grid\"\n[[vary]]\nkey = \"x\"\nvalus = [1]\n");
  const CommandResult r = labrador("study " + quoted(study.string()) + " -o bad");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'vary[0].valus'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work() / "bad"));
}

TEST_F(Study, ShippedStudiesAreListedAndAreNotScenarios) {
  const CommandResult list = labrador("list");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_EQ(lines_with(list.out, "studies/autumn-monte-carlo").size(), 1u) << list.out;
  const CommandResult run = labrador("run studies/autumn-monte-carlo -o a");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("labrador study studies/autumn-monte-carlo"), std::string::npos) << run.err;
  const CommandResult missing = labrador("study studies/no-such-study -o a");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nor a built-in study"), std::string::npos) << missing.err;
}

// The cells of the last line of a CSV.
std::vector<std::string> last_row(const std::string& csv) {
  std::string line = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  if (!line.empty() && line.back() == '\n') line.pop_back();
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
  return cells;
}

TEST_F(Study, OptimisationWritesItsHistoryAndABestScenarioThatRunsAsIs) {
  const fs::path file = scenario("opt.toml", R"(
base = "validation/ideal-stop"
kind = "optimisation"
max_evaluations = 20
[[vary]]
key = "environment.initial_speed"
unit = "m/s"
min = 10
max = 40
[[objective]]
measure = "stopping_distance_m"
target = 300
)");
  const CommandResult r = labrador("study " + quoted(file.string()) + " -o o");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("20 evaluations"), std::string::npos) << r.out;
  EXPECT_EQ(entries(work() / "o"),
            (std::set<std::string>{".labrador-manifest", "best.csv", "best.toml", "evaluations.csv",
                                   "figure-stopping_distance_against_1.svg", "figure-stopping_distance_cdf.svg",
                                   "figure-stopping_distance_histogram.svg", "report.html", "runs.csv",
                                   "study.resolved.toml"}));
  EXPECT_EQ(lines_with(read_text(work() / "o" / "evaluations.csv"), ",1,0,").size(), 20u);
  // best.csv: evaluation, speed, feasible, violation, stopping distance.
  const std::vector<std::string> best = last_row(read_text(work() / "o" / "best.csv"));
  ASSERT_EQ(best.size(), 5u);
  const CommandResult run = labrador("run o/best.toml -q -o b");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json summary = nlohmann::json::parse(read_text(work() / "b" / "summary.json"));
  EXPECT_DOUBLE_EQ(summary["stopping_distance_m"].get<double>(), std::stod(best[4]));
  EXPECT_NEAR(std::stod(best[4]), 300.0, 5.0);
}

TEST_F(Study, SeveralObjectivesDrawTheirParetoFrontInTheReport) {
  const fs::path file = scenario("front.toml", R"(
base = "validation/ideal-stop"
kind = "optimisation"
population = 8
generations = 2
[[vary]]
key = "environment.initial_speed"
unit = "m/s"
min = 10
max = 40
[[objective]]
measure = "stopping_distance_m"
sense = "minimise"
[[objective]]
measure = "stopping_time_s"
sense = "maximise"
)");
  const CommandResult r = labrador("study " + quoted(file.string()) + " -o o -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = read_text(work() / "o" / "report.html");
  EXPECT_NE(report.find("The Pareto front of the optimisation: stopping_distance_m against stopping_time_s"),
            std::string::npos);
  // Every point of the figure is a row of pareto.csv.
  const std::string svg = read_text(work() / "o" / "figure-pareto_front.svg");
  const std::size_t front = lines_with(read_text(work() / "o" / "pareto.csv"), ",1,").size();
  EXPECT_GT(front, 1u);
  std::size_t points = 0;
  for (std::size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) ++points;
  EXPECT_EQ(points, front);
}

TEST_F(Study, ShippedCalibrationRecoversTheMu0OfItsMeasuredRun) {
  const fs::path study = fs::path(LABRADOR_SOURCE_DIR) / "scenarios" / "studies" / "calibration-mu0.toml";
  const CommandResult r = labrador("study " + quoted(study.string()) + " -o c -j 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // fit.csv: key, unit, start, fitted, standard error, min, max.
  const std::vector<std::string> fit = last_row(read_text(work() / "c" / "fit.csv"));
  ASSERT_EQ(fit.size(), 7u);
  EXPECT_EQ(fit[2], "0.12");
  EXPECT_NEAR(std::stod(fit[3]), 0.07, 0.005);
  EXPECT_GT(std::stod(fit[4]), 0.0);
  const std::string traces = read_text(work() / "c" / "traces.csv");
  EXPECT_EQ(traces.substr(0, traces.find('\n')),
            "time,measured.speed_mps,simulated.speed_mps,measured.distance_m,simulated.distance_m");
  // By name, as `labrador list` offers it: the measured run is built in beside the study.
  const CommandResult by_name = labrador("study studies/calibration-mu0 -o d -j 2");
  ASSERT_EQ(by_name.exit_code, 0) << by_name.err;
  EXPECT_EQ(read_text(work() / "d" / "fit.csv"), read_text(work() / "c" / "fit.csv"));
}

}  // namespace
}  // namespace labrador::cli_test
