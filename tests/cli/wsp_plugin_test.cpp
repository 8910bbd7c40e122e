// Plug-in WSP controllers through the CLI (docs/wsp.md "Plug-in controllers"):
// labrador hands a plug-in scenario to labrador-study; the example plug-in
// runs and controls the slide; bad plug-ins are refused before any run (exit
// 2) and misbehaving ones end the run with a message and nothing written (exit 3).
#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

const fs::path plugins = LABRADOR_TEST_PLUGIN_DIR;
const fs::path example_dir = LABRADOR_EXAMPLE_PLUGIN_DIR;
const fs::path example_scenario = example_dir / "example-wsp-plugin.toml";
const std::string criteria =
    " --criteria " + quoted(std::string(LABRADOR_SOURCE_DIR) + "/scenarios/wsp-tests/en15595.toml");

class WspPluginTest : public CliTest {
 protected:
  // A short low-adhesion stop whose WSP is the plug-in at `plugin`.
  fs::path plugin_scenario(const std::string& plugin, const std::string& options = "",
                           const std::string& extra = "") const {
    return scenario("plugin.toml",
                    "[train]\npreset = \"class158-tare\"\n"
                    "[train.all_vehicles.wsp]\nenabled = true\ncontroller = \"plugin\"\n"
                    "plugin = " +
                        nlohmann::json(plugin).dump() + "\nplugin_options = \"" + options + "\"\n" + extra +
                        "[environment]\ninitial_speed = \"60 km/h\"\n"
                        "brake_demand = { demand = \"emergency\" }\n"
                        "[[environment.adhesion]]\ncondition = \"wet\"\nmu0 = 0.06\n");
  }

  nlohmann::json summary(const fs::path& out) const {
    return nlohmann::json::parse(read_text(work() / out / "summary.json"));
  }

  // The run ends with exit 3, a message naming the plug-in and `what`, and no output.
  void expect_abandoned(const CommandResult& r, const std::string& what) const {
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.err.find("WSP plug-in 'faulty test plug-in' (" + (plugins / "faulty_wsp.so").string() + ")"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("channel 1 at t = 1."), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nothing written"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(work() / "out"));
  }
};

TEST_F(WspPluginTest, ExamplePluginReleasesOnLowAdhesionAndTheWheelsDoNotLock) {
  const CommandResult with = labrador("run -q " + quoted(example_scenario.string()) + " -o with");
  ASSERT_EQ(with.exit_code, 0) << with.err;
  const CommandResult without = labrador("run -q " + quoted(example_scenario.string()) +
                                         " --set train.all_vehicles.wsp.enabled=false -o without");
  ASSERT_EQ(without.exit_code, 0) << without.err;
  const nlohmann::json w = summary("with");
  const nlohmann::json none = summary("without");
  ASSERT_TRUE(w["stopped"].get<bool>());
  EXPECT_GT(w["wsp"]["cycles"].get<int>(), 0);
  EXPECT_EQ(none["wsp"]["cycles"].get<int>(), 0);
  for (std::size_t j = 0; j < w["wheelsets"].size(); ++j) {
    // Without WSP the emergency brake locks the wheels on μ0 = 0.06 for seconds;
    // the plug-in keeps them turning (a lock of at most a few samples).
    EXPECT_GT(none["wheelsets"][j]["longest_lock_s"].get<double>(), 1.0) << j;
    EXPECT_LT(w["wheelsets"][j]["longest_lock_s"].get<double>(), 0.1) << j;
    EXPECT_LT(w["wheelsets"][j]["max_creepage"].get<double>(), 0.5) << j;
  }
  // A sliding, locked wheel has lost adhesion (paper §3.6): the WSP stop is shorter.
  EXPECT_LT(w["stopping_distance_m"].get<double>(), none["stopping_distance_m"].get<double>());
}

TEST_F(WspPluginTest, ExamplePluginAsThePaperControllerGivesThePaperControllersStop) {
  // Without its deceleration and hold terms the example is the paper's
  // two-state controller (reapply_delay = 0): the same stop, to the bit.
  const CommandResult plugin = labrador("run -q " + quoted(example_scenario.string()) +
                                        " --set 'train.all_vehicles.wsp.plugin_options=\"release_deceleration=0 "
                                        "hold_slide=0\"' -o plugin");
  ASSERT_EQ(plugin.exit_code, 0) << plugin.err;
  const CommandResult builtin = labrador("run -q " + quoted(example_scenario.string()) +
                                         " --set train.all_vehicles.wsp.controller=paper"
                                         " --set 'train.all_vehicles.wsp.plugin=\"\"' -o builtin");
  ASSERT_EQ(builtin.exit_code, 0) << builtin.err;
  const nlohmann::json p = summary("plugin");
  const nlohmann::json b = summary("builtin");
  EXPECT_GT(b["wsp"]["cycles"].get<int>(), 0);
  EXPECT_EQ(p["wsp"]["cycles"], b["wsp"]["cycles"]);
  EXPECT_EQ(p["stopping_distance_m"].get<double>(), b["stopping_distance_m"].get<double>());
  EXPECT_EQ(p["wheelsets"], b["wheelsets"]);
}

TEST_F(WspPluginTest, WspTestAndCheckRunTheExamplePlugin) {
  const CommandResult check = labrador("check " + quoted(example_scenario.string()));
  EXPECT_EQ(check.exit_code, 0) << check.err;
  const CommandResult r = labrador("wsp-test -q " + quoted(example_scenario.string()) + criteria + " -o wsp");
  // Pass or fail against the criteria (exit 0 or 4), but a whole programme run.
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 4) << r.exit_code << r.err;
  const std::string table = read_text(work() / "wsp" / "wsp-test.csv");
  EXPECT_GT(lines_with(table, "km/h").size() + lines_with(table, ",").size(), 4u) << table;
  EXPECT_TRUE(fs::exists(work() / "wsp" / "report.html"));
}

TEST_F(WspPluginTest, BadPluginsAreRefusedBeforeAnyRun) {
  const fs::path not_a_library = scenario("text.so", "not a shared library\n");
  const struct {
    std::string plugin, options, expected;
  } cases[] = {
      {(in() / "missing.so").string(), "", "does not exist: expected a shared library"},
      {not_a_library.string(), "", "cannot be loaded as a shared library"},
      {(plugins / "faulty_wsp_abi99.so").string(), "", "has ABI version 99, expected 1"},
      {(plugins / "faulty_wsp_no_entry.so").string(), "", "has no symbol labrador_wsp_controller_entry"},
      {(plugins / "faulty_wsp_no_sample.so").string(), "", "has no sample function"},
      {(plugins / "faulty_wsp.so").string(), "fault=refuse", "refused channel 1: this test plug-in refuses"},
  };
  for (const auto& c : cases) {
    const fs::path file = plugin_scenario(c.plugin, c.options);
    for (const char* command : {"run -o out", "check"}) {
      const CommandResult r = labrador(std::string(command) + " " + quoted(file.string()));
      EXPECT_EQ(r.exit_code, 2) << command << " " << c.plugin << ": " << r.err;
      EXPECT_NE(r.err.find("plugin.toml:"), std::string::npos) << r.err;  // where the scenario names it
      EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
      EXPECT_FALSE(fs::exists(work() / "out"));
    }
  }
}

TEST_F(WspPluginTest, APluginPathIsRelativeToTheScenarioFile) {
  fs::copy_file(plugins / "faulty_wsp.so", in() / "near.so");
  const CommandResult r = labrador("run -q " + quoted(plugin_scenario("near.so").string()) + " -o out");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(WspPluginTest, PluginWithoutControllerPluginIsRefused) {
  const fs::path file = scenario("both.toml",
                                 "[train]\npreset = \"class158-tare\"\nall_vehicles.wsp = { enabled = true, plugin "
                                 "= \"x.so\" }\n");
  const CommandResult r = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("no plug-in unless controller = \"plugin\""), std::string::npos) << r.err;
}

TEST_F(WspPluginTest, ACrashingPluginEndsTheRunNamingIt) {
  const fs::path file = plugin_scenario((plugins / "faulty_wsp.so").string(), "fault=crash at=1");
  expect_abandoned(labrador("run " + quoted(file.string()) + " -o out"), "crashed: SIGSEGV");
  expect_abandoned(labrador("wsp-test " + quoted(file.string()) + criteria + " -o out"), "crashed: SIGSEGV");
}

TEST_F(WspPluginTest, AnAbortingPluginEndsTheRunNamingIt) {
  const fs::path file = plugin_scenario((plugins / "faulty_wsp.so").string(), "fault=abort at=1");
  expect_abandoned(labrador("run " + quoted(file.string()) + " -o out"), "aborted (SIGABRT)");
}

TEST_F(WspPluginTest, AHangingPluginEndsTheRunAfterItsBudget) {
  const fs::path file =
      plugin_scenario((plugins / "faulty_wsp.so").string(), "fault=hang at=1", "plugin_budget = \"0.2 s\"\n");
  expect_abandoned(labrador("run " + quoted(file.string()) + " -o out"),
                   "did not return within its budget wsp.plugin_budget = 0.200 s");
}

TEST_F(WspPluginTest, AnInvalidCommandEndsTheRun) {
  const fs::path file = plugin_scenario((plugins / "faulty_wsp.so").string(), "fault=command at=1 command=7");
  expect_abandoned(labrador("run " + quoted(file.string()) + " -o out"),
                   "returned the valve command 7, not one of 0 (apply), 1 (hold) or 2 (dump)");
}

TEST_F(WspPluginTest, AFailedStatusEndsTheRunWithThePluginsReason) {
  const fs::path file = plugin_scenario((plugins / "faulty_wsp.so").string(), "fault=status at=1");
  expect_abandoned(labrador("run " + quoted(file.string()) + " -o out"),
                   "returned status 5: the test plug-in's sensor failed");
}

}  // namespace
}  // namespace labrador::cli_test
