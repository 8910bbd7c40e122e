// tests/cli/bad_input_test.cpp — bad input through the real command line.
//
// Each bad scenario is given to `labrador check` and to `labrador run`: both
// must exit with 2 (bad input) and report the problem once, on one line that
// starts with file:line: and names the key path, the value as written and what
// was expected; `run` must leave no output (no directory, no temporary). Then
// the output-directory rules of `run`, and the exit codes of the other commands.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

struct BadInputCase {
  std::string name;
  std::string toml;
  int line = 0;                       // line the problem must be reported at
  std::string key;                    // dotted key path; empty for a syntax error
  std::string value;                  // value as written (quotes removed); empty when none is shown
  std::vector<std::string> expected;  // fragments that say what is wrong and what was expected
};

// Test names and failure messages show the case's name, not its bytes.
void PrintTo(const BadInputCase& c, std::ostream* os) { *os << c.name; }

std::vector<BadInputCase> bad_input_cases() {
  return {
      {"unknown_key_in_environment",
       "[train]\n"
       "preset = \"class158-tare\"\n"
       "\n"
       "[environment]\n"
       "initial_sped = \"90 mph\"\n",
       5,
       "environment.initial_sped",
       "",
       {"unknown key", "initial_speed"}},
      {"unknown_key_in_second_vehicle",
       "[[train.vehicles]]\n"
       "name = \"DMSL\"\n"
       "\n"
       "[[train.vehicles]]\n"
       "name = \"DMS\"\n"
       "brake_mas = \"40 t\"\n",
       6,
       "train.vehicles[1].brake_mas",
       "",
       {"unknown key", "mass", "wheelset_spacing"}},
      {"vehicles_next_to_a_preset",
       "[train]\n"
       "preset = \"class158-tare\"\n"
       "\n"
       "[[train.vehicles]]\n"
       "name = \"Solo\"\n",
       4,
       "train.vehicles",
       "",
       {"train.preset", "[[train.overrides]]", "without a preset"}},
      {"override_selects_no_vehicle",
       "[train]\n"
       "preset = \"class158-tare\"\n"
       "\n"
       "[[train.overrides]]\n"
       "vehicle = 3\n"
       "mass = \"40 t\"\n",
       4,
       "train.overrides[0].vehicle",
       "3",
       {"selects no vehicle", "1 to 2"}},
      {"mass_is_a_boolean",
       "[[train.vehicles]]\n"
       "name = \"A\"\n"
       "mass = true\n",
       3,
       "train.vehicles[0].mass",
       "true",
       {"expected a mass", "kg"}},
      {"demand_is_a_number",
       "[environment]\n"
       "brake_demand = { demand = 3 }\n",
       2,
       "environment.brake_demand.demand",
       "3",
       {"a string"}},
      {"brake_demand_is_not_a_table",
       "[environment]\n"
       "initial_speed = \"90 mph\"\n"
       "brake_demand = \"notch 3\"\n",
       3,
       "environment.brake_demand",
       "notch 3",
       {"a table"}},
      {"adhesion_condition_without_name",
       "[[adhesion_conditions]]\n"
       "mu0 = 0.2\n",
       1,
       "adhesion_conditions[0].name",
       "",
       {"a non-empty name"}},
      {"unknown_unit",
       "[environment]\n"
       "initial_speed = \"90 mpg\"\n",
       2,
       "environment.initial_speed",
       "90 mpg",
       {"unknown unit \"mpg\"", "expected a speed", "mph", "km/h"}},
      {"unit_of_another_dimension",
       "[environment]\n"
       "initial_speed = \"90 m\"\n",
       2,
       "environment.initial_speed",
       "90 m",
       {"is a length", "expected a speed", "mph"}},
      {"negative_mass",
       "[[train.vehicles]]\n"
       "mass = \"-3 t\"\n",
       2,
       "train.vehicles[0].mass",
       "-3 t",
       {"≥ 1000 kg", "≤ 200000 kg"}},
      {"negative_mass_for_all_vehicles",
       "[train]\n"
       "preset = \"class158-tare\"\n"
       "all_vehicles = { mass = \"-3 t\" }\n",
       3,
       "train.all_vehicles.mass",
       "-3 t",
       {"≥ 1000 kg"}},
      {"mu0_zero_in_named_condition",
       "[[adhesion_conditions]]\n"
       "name = \"greasy\"\n"
       "mu0 = 0\n"
       "A = 0.4\n"
       "B = \"0.6 s/m\"\n"
       "kA = 0.3\n"
       "kS = 0.1\n"
       "\n"
       "[[environment.adhesion]]\n"
       "condition = \"greasy\"\n",
       3,
       "adhesion_conditions[0].mu0",
       "0",
       {"> 0"}},
      {"mu0_zero_as_segment_override",
       "[[environment.adhesion]]\n"
       "to = \"300 m\"\n"
       "condition = \"dry\"\n"
       "\n"
       "[[environment.adhesion]]\n"
       "from = \"300 m\"\n"
       "condition = \"wet\"\n"
       "mu0 = 0.0\n",
       8,
       "environment.adhesion[1].mu0",
       "0.0",
       {"> 0"}},
      {"kS_above_kA_in_named_condition",
       "[[adhesion_conditions]]\n"
       "name = \"greasy\"\n"
       "mu0 = 0.1\n"
       "A = 0.4\n"
       "B = 0.6\n"
       "kA = 0.1\n"
       "kS = 0.3\n",
       7,
       "adhesion_conditions[0].kS",
       "0.3",
       {"kS ≤ kA"}},
      {"kS_above_kA_after_segment_overrides",
       "[[environment.adhesion]]\n"
       "to = \"300 m\"\n"
       "\n"
       "[[environment.adhesion]]\n"
       "from = \"300 m\"\n"
       "condition = \"wet\"\n"
       "kA = 0.2\n"
       "kS = 0.5\n",
       8,
       "environment.adhesion[1].kS",
       "0.5",
       {"kS ≤ kA"}},
      {"overlapping_adhesion_segments",
       "[[environment.adhesion]]\n"
       "to = \"300 m\"\n"
       "condition = \"dry\"\n"
       "\n"
       "[[environment.adhesion]]\n"
       "from = \"250 m\"\n"
       "condition = \"wet\"\n",
       6,
       "environment.adhesion[1].from",
       "250 m",
       {"contiguous", "overlap", "300 m"}},
      {"gapped_adhesion_segments",
       "[[environment.adhesion]]\n"
       "to = \"300 m\"\n"
       "condition = \"dry\"\n"
       "\n"
       "[[environment.adhesion]]\n"
       "from = \"350 m\"\n"
       "condition = \"wet\"\n",
       6,
       "environment.adhesion[1].from",
       "350 m",
       {"contiguous", "gap", "300 m"}},
      {"first_adhesion_segment_with_finite_from",
       "[[environment.adhesion]]\n"
       "from = \"10 m\"\n"
       "to = \"300 m\"\n"
       "\n"
       "[[environment.adhesion]]\n"
       "from = \"300 m\"\n"
       "condition = \"wet\"\n",
       2,
       "environment.adhesion[0].from",
       "10 m",
       {"first segment", "omit `from`"}},
      {"last_adhesion_segment_with_finite_to",
       "[[environment.adhesion]]\n"
       "to = \"300 m\"\n",
       2,
       "environment.adhesion[0].to",
       "300 m",
       {"last segment", "omit `to`"}},
      {"overlapping_gradient_segments",
       "[[environment.gradient]]\n"
       "to = \"1 km\"\n"
       "gradient = \"1 in 70 falling\"\n"
       "\n"
       "[[environment.gradient]]\n"
       "from = \"900 m\"\n",
       6,
       "environment.gradient[1].from",
       "900 m",
       {"contiguous", "overlap", "1000 m"}},
      {"unknown_adhesion_condition",
       "[[adhesion_conditions]]\n"
       "name = \"greasy\"\n"
       "mu0 = 0.1\n"
       "\n"
       "[[environment.adhesion]]\n"
       "condition = \"icy\"\n",
       6,
       "environment.adhesion[0].condition",
       "icy",
       {"\"dry\"", "\"wet\"", "\"greasy\""}},
      {"unknown_preset",
       "name = \"x\"\n"
       "[train]\n"
       "preset = \"class158\"\n",
       3,
       "train.preset",
       "class158",
       {"class153", "class158-tare", "class158-crush"}},
      {"units_out_of_range",
       "[train]\n"
       "preset = \"class153\"\n"
       "units = 0\n",
       3,
       "train.units",
       "0",
       {"from 1 to 100"}},
      {"bad_brake_demand_text",
       "[environment]\n"
       "brake_demand = { demand = \"notch 7\" }\n",
       2,
       "environment.brake_demand.demand",
       "notch 7",
       {"notch 3", "emergency", "%g"}},
      {"bad_brake_demand_in_schedule",
       "[environment.brake_demand]\n"
       "demand = \"notch 1\"\n"
       "\n"
       "[[environment.brake_demand.schedule]]\n"
       "time = \"2 s\"\n"
       "demand = \"notch 2\"\n"
       "\n"
       "[[environment.brake_demand.schedule]]\n"
       "time = \"4 s\"\n"
       "demand = \"full\"\n",
       10,
       "environment.brake_demand.schedule[1].demand",
       "full",
       {"notch 3", "emergency"}},
      {"schedule_mixing_time_and_position",
       "[environment.brake_demand]\n"
       "demand = \"notch 1\"\n"
       "\n"
       "[[environment.brake_demand.schedule]]\n"
       "time = \"2 s\"\n"
       "demand = \"notch 2\"\n"
       "\n"
       "[[environment.brake_demand.schedule]]\n"
       "position = \"100 m\"\n"
       "demand = \"notch 3\"\n",
       8,
       "environment.brake_demand.schedule[1]",
       "",
       {"every step of the schedule by time"}},
      {"unknown_output_signal",
       "[simulation]\n"
       "outputs = [\"speed\", \"creep\"]\n",
       2,
       "simulation.outputs[1]",
       "creep",
       {"a signal name", "creepage"}},
      {"output_wheelset_beyond_the_train",
       "[train]\n"
       "preset = \"class158-tare\"\n"
       "\n"
       "[simulation]\n"
       "outputs = [\"speed\", \"ws3-9.creepage\"]\n",
       5,
       "simulation.outputs[1]",
       "ws3-9.creepage",
       {"ws1 to ws8"}},
      {"output_pattern_malformed",
       "[simulation]\n"
       "outputs = [\"ws.creepage\"]\n",
       2,
       "simulation.outputs[0]",
       "ws.creepage",
       {"PLACE.SIGNAL", "wsN-M"}},
      {"output_pattern_unknown_signal_at_a_place",
       "[simulation]\n"
       "outputs = [\"veh1.creep\"]\n",
       2,
       "simulation.outputs[0]",
       "veh1.creep",
       {"a signal name", "creepage", "gradient"}},
      {"all_vehicles_breaks_a_later_vehicle",
       "[train]\n"
       "all_vehicles = { wheelset_spacing = \"5 m\" }\n"
       "\n"
       "[[train.vehicles]]\n"
       "name = \"A\"\n"
       "\n"
       "[[train.vehicles]]\n"
       "name = \"B\"\n"
       "bogie_spacing = \"4 m\"\n",
       2,
       "train.all_vehicles.bogie_spacing",
       "",
       {"train.vehicles[1]", "bogie_spacing > wheelset_spacing"}},
      {"toml_syntax_error_unterminated_string",
       "name = \"x\"\n"
       "[environment]\n"
       "initial_speed = \"90 mph\n",
       3,
       "",
       "",
       {"TOML syntax error", "a valid TOML document"}},
      {"toml_syntax_error_key_defined_twice",
       "[environment]\n"
       "initial_speed = \"90 mph\"\n"
       "\n"
       "initial_speed = \"80 mph\"\n",
       4,
       "",
       "",
       {"TOML syntax error"}},
  };
}

class BadInput : public CliTest, public ::testing::WithParamInterface<BadInputCase> {
 protected:
  // The case's file. A scenario must name its train, and one without would
  // stop at that before the later checks that most cases probe, so a case
  // that names none is given one at its end (its line numbers unchanged).
  fs::path bad_file() const {
    const std::string& toml = GetParam().toml;
    return scenario("bad.toml",
                    toml.find("train") == std::string::npos ? toml + "\n[train]\npreset = \"class158-tare\"\n" : toml);
  }

  // The one stderr line that reports the case's problem, checked in full.
  void expect_reported(const fs::path& file, const std::string& err) const {
    const BadInputCase& c = GetParam();
    const std::string at = file.string() + ":" + std::to_string(c.line) + ":";
    const std::vector<std::string> lines = lines_with(err, c.key.empty() ? at : "'" + c.key + "'");
    ASSERT_EQ(lines.size(), 1u) << "the problem should be reported exactly once; stderr:\n" << err;
    const std::string& line = lines.front();
    EXPECT_EQ(line.rfind(at, 0), 0u) << "should start with " << at << "\n" << line;
    if (!c.key.empty()) {
      const std::string key = "'" + c.key + "'";
      const std::size_t k = line.find(key);
      if (c.value.empty()) {
        EXPECT_EQ(line.compare(k + key.size(), 2, ": "), 0) << "no value expected after the key\n" << line;
      } else {
        // "'key' = <value>: expected …": the value as written, quotes aside.
        ASSERT_EQ(line.compare(k + key.size(), 3, " = "), 0) << "a value should follow the key\n" << line;
        const std::size_t begin = k + key.size() + 3;
        const std::size_t end = line.find(": ", begin);
        ASSERT_NE(end, std::string::npos) << line;
        std::string shown = line.substr(begin, end - begin);
        if (shown.size() >= 2 && (shown.front() == '\'' || shown.front() == '"') && shown.back() == shown.front()) {
          shown = shown.substr(1, shown.size() - 2);
        }
        EXPECT_EQ(shown, c.value) << line;
      }
    }
    EXPECT_NE(line.find("expected"), std::string::npos) << line;
    for (const std::string& fragment : c.expected) {
      EXPECT_NE(line.find(fragment), std::string::npos) << "missing \"" << fragment << "\" in\n" << line;
    }
  }
};

TEST_P(BadInput, CheckExitsWithBadInputAndLocatesTheProblem) {
  const fs::path file = bad_file();
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out.find("OK"), std::string::npos) << r.out;
  expect_reported(file, r.err);
}

TEST_P(BadInput, RunExitsWithBadInputAndWritesNothing) {
  const fs::path file = bad_file();
  const fs::path out = work() / "out";
  const CommandResult r = labrador("run " + quoted(file.string()) + " -o " + quoted(out.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_reported(file, r.err);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(entries(work()).empty()) << "no partial output or temporary directory may be left";
  EXPECT_EQ(entries(in()), std::set<std::string>{"bad.toml"});
}

TEST_P(BadInput, RunWithTheDefaultOutputDirectoryWritesNothing) {
  const fs::path file = bad_file();
  const CommandResult r = labrador("run -q " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(entries(work()).empty()) << "results/ must not be created for bad input";
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInput, ::testing::ValuesIn(bad_input_cases()),
                         [](const ::testing::TestParamInfo<BadInputCase>& param_info) {
                           return param_info.param.name;
                         });

// ---- output directory -------------------------------------------------------

using CliOutput = CliTest;

const std::set<std::string> result_files{".labrador-manifest", "events.csv", "scenario.resolved.toml", "summary.json",
                                         "timeseries.csv"};

TEST_F(CliOutput, ParentIsARegularFile) {
  const fs::path plain = work() / "plain.txt";
  write_text(plain, "not a directory\n");
  const CommandResult r = labrador("run -q -o " + quoted((plain / "sub").string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(plain.string()), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_regular_file(plain));
  EXPECT_EQ(read_text(plain), "not a directory\n");
  EXPECT_EQ(entries(work()), std::set<std::string>{"plain.txt"});
}

TEST_F(CliOutput, UnderProc) {
  const fs::path out = "/proc/labrador-x-" + std::to_string(::getpid());
  const CommandResult r = labrador("run -q -o " + quoted(out.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("labrador: "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliOutput, OutputPathIsAnExistingFile) {
  const fs::path plain = work() / "out";
  write_text(plain, "keep\n");
  const CommandResult r = labrador("run -q --force -o " + quoted(plain.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(plain), "keep\n");
  EXPECT_EQ(entries(work()), std::set<std::string>{"out"});
}

TEST_F(CliOutput, ExistingNonEmptyDirectoryIsRefusedWithoutForce) {
  const fs::path out = work() / "out";
  fs::create_directories(out / "nested");
  write_text(out / "keep.txt", "precious\n");
  write_text(out / "nested" / "deep.txt", "also precious\n");
  const CommandResult r = labrador("run -q -o " + quoted(out.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(out.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(entries(out), (std::set<std::string>{"keep.txt", "nested"}));
  EXPECT_EQ(read_text(out / "keep.txt"), "precious\n");
  EXPECT_EQ(read_text(out / "nested" / "deep.txt"), "also precious\n");
  EXPECT_EQ(entries(work()), std::set<std::string>{"out"}) << "no temporary directory may be left";
}

TEST_F(CliOutput, ForceReplacesAnExistingResultsDirectory) {
  const fs::path out = work() / "out";
  ASSERT_EQ(labrador("run -q -o " + quoted(out.string())).exit_code, 0);
  const CommandResult r = labrador("run -q --force -o " + quoted(out.string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(out), result_files);
  EXPECT_EQ(entries(work()), std::set<std::string>{"out"}) << "no temporary directory may be left";
}

TEST_F(CliOutput, ForceWithATrailingSlashReplacesTheDirectory) {
  const fs::path out = work() / "out";
  ASSERT_EQ(labrador("run -q -o " + quoted(out.string())).exit_code, 0);
  const CommandResult r = labrador("run -q --force -o " + quoted(out.string() + "/"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(out), result_files);
  EXPECT_EQ(entries(work()), std::set<std::string>{"out"});
}

TEST_F(CliOutput, NewDirectoryWithATrailingSlash) {
  const CommandResult r = labrador("run -q -o new/");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(work() / "new"), result_files);
  EXPECT_EQ(entries(work()), std::set<std::string>{"new"});
}

TEST_F(CliOutput, ExistingEmptyDirectoryIsUsedWithoutForce) {
  fs::create_directories(work() / "out");
  const CommandResult r = labrador("run -q -o out");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(work() / "out"), result_files);
}

TEST_F(CliOutput, MissingParentsAreCreated) {
  const CommandResult r = labrador("run -q -o a/b/out");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(work() / "a" / "b" / "out"), result_files);
}

TEST_F(CliOutput, CurrentDirectoryIsNeverReplaced) {
  write_text(work() / "mine.toml", "name = \"mine\"\n");
  for (const std::string dir : {".", "./", ".."}) {
    const CommandResult r = labrador("run -q --force -o " + dir);
    EXPECT_EQ(r.exit_code, 2) << dir << ": " << r.err;
    EXPECT_NE(r.err.find("current directory"), std::string::npos) << r.err;
    EXPECT_EQ(entries(work()), std::set<std::string>{"mine.toml"}) << dir;
    EXPECT_EQ(read_text(work() / "mine.toml"), "name = \"mine\"\n");
  }
}

TEST_F(CliOutput, DefaultOutputDirectoryIsResultsSlashScenarioName) {
  const CommandResult r = labrador("run -q");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(work() / "results" / "default"), result_files);

  const fs::path file =
      scenario("slow.toml", "[train]\npreset = \"class153\"\n[environment]\ninitial_speed = \"10 mph\"\n");
  const CommandResult named = labrador("run -q " + quoted(file.string()));
  EXPECT_EQ(named.exit_code, 0) << named.err;
  EXPECT_EQ(entries(work() / "results" / "slow"), result_files);
}

// ---- commands ---------------------------------------------------------------

using CliCommands = CliTest;

TEST_F(CliCommands, CheckAcceptsAGoodFile) {
  const fs::path file = scenario("good.toml",
                                 "[train]\n"
                                 "preset = \"class158-tare\"\n"
                                 "\n"
                                 "[environment]\n"
                                 "initial_speed = \"75 mph\"\n"
                                 "brake_demand = { demand = \"emergency\" }\n");
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find(file.string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("OK"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 vehicle(s), 8 wheelsets"), std::string::npos) << r.out;
  EXPECT_TRUE(entries(work()).empty()) << "check writes nothing";
}

TEST_F(CliCommands, CheckOfAMissingFileIsBadInput) {
  const fs::path file = in() / "none.toml";
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.toml"), std::string::npos) << r.err;
}

TEST_F(CliCommands, CheckWithoutAFileIsBadInput) { EXPECT_EQ(labrador("check").exit_code, 2); }

TEST_F(CliCommands, Help) {
  const CommandResult r = labrador("--help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* word : {"run", "check", "params", "Exit codes"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word << "\n" << r.out;
  }
}

TEST_F(CliCommands, RunHelp) {
  const CommandResult r = labrador("run --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("--force"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--output"), std::string::npos) << r.out;
  EXPECT_TRUE(entries(work()).empty()) << "--help runs nothing";
}

TEST_F(CliCommands, ParamsListsEveryKind) {
  const CommandResult r = labrador("params");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* key :
       {"environment.initial_speed", "train.vehicles[].mass", "environment.adhesion[].mu0", "simulation.outputs",
        "train.preset", "train.all_vehicles", "train.units", "train.overrides[].unit_vehicle"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  }
}

TEST_F(CliCommands, ParamsJsonIsJson) {
  const CommandResult r = labrador("params --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  bool found = false;
  for (const nlohmann::json& row : j) {
    ASSERT_TRUE(row.contains("key")) << row.dump();
    if (row["key"] == "environment.initial_speed") {
      found = true;
      EXPECT_EQ(row["unit"], "m/s");
    }
  }
  EXPECT_TRUE(found);
}

TEST_F(CliCommands, QuietRunPrintsNothing) {
  const CommandResult r = labrador("run -q -o out");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST_F(CliCommands, UnknownSubcommandIsBadInput) {
  EXPECT_EQ(labrador("frobnicate").exit_code, 2);
  EXPECT_TRUE(entries(work()).empty());
}

TEST_F(CliCommands, NoSubcommandIsBadInput) { EXPECT_EQ(labrador("").exit_code, 2); }

TEST_F(CliCommands, UnknownOptionIsBadInput) {
  EXPECT_EQ(labrador("run --frobnicate -o out").exit_code, 2);
  EXPECT_TRUE(entries(work()).empty());
}

}  // namespace
}  // namespace labrador::cli_test
