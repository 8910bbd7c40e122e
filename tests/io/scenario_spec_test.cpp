// tests/io/scenario_spec_test.cpp — setting up the train: preset, units,
// all_vehicles and per-vehicle overrides, and the ambiguous combinations that
// must be errors saying what to write instead.
#include "io/scenario_spec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "io/embedded_files.hpp"
#include "io/input_error.hpp"
#include "io/param_reference.hpp"
#include "io/scenario_loader.hpp"
#include "support/problems.hpp"

namespace labrador::io {
namespace {

LoadedScenario load(const std::string& text) { return load_scenario_text(text, "test.toml"); }

std::vector<InputProblem> problems_of(const std::string& text) { return testing::problems_of(load, text); }

const std::string two_units = "[train]\npreset = \"class158-tare\"\nunits = 2\n";

std::vector<double> masses(const LoadedScenario& s) {
  std::vector<double> m;
  for (const VehicleParams& v : s.scenario.train.vehicles) m.push_back(v.mass);
  return m;
}

// ---- the library example ------------------------------------------------------

TEST(TrainOverrides, TwoUnitsWithASanderOnTheLeadingCarOfEachUnit) {
  const LoadedScenario s = load_scenario_text(*find_embedded_file("library/class158-2units-lead-sanders.toml"), "x");
  const std::vector<VehicleParams>& v = s.scenario.train.vehicles;
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].name, "DMSL");
  EXPECT_EQ(v[2].name, "DMSL");
  EXPECT_EQ(v[0].sander.wheelsets, std::vector<int>{1});
  EXPECT_TRUE(v[1].sander.wheelsets.empty());
  EXPECT_EQ(v[2].sander.wheelsets, std::vector<int>{1});
  EXPECT_TRUE(v[3].sander.wheelsets.empty());
  // In the model: two sanders, on the first wheelset of cars 1 and 3 (4 wheelsets a car).
  ASSERT_EQ(s.model.sanders.size(), 2u);
  EXPECT_EQ(s.model.sanders[0].wheelset, 0u);
  EXPECT_EQ(s.model.sanders[1].wheelset, 8u);
  for (const VehicleModel& vm : s.model.vehicles) EXPECT_TRUE(vm.wsp.enabled) << "all_vehicles still applies";
}

TEST(TrainOverrides, VehicleCountsInTheWholeTrainAfterUnits) {
  const LoadedScenario s = load(two_units + "[[train.overrides]]\nvehicle = 3\nmass = \"45 t\"\n");
  EXPECT_EQ(masses(s), (std::vector<double>{38500, 38500, 45000, 38500}));
}

TEST(TrainOverrides, VehicleNameSelectsEveryVehicleOfThatName) {
  const LoadedScenario s = load(two_units + "[[train.overrides]]\nvehicle_name = \"DMS\"\nmass = \"45 t\"\n");
  EXPECT_EQ(masses(s), (std::vector<double>{38500, 45000, 38500, 45000}));
}

TEST(TrainOverrides, OverridesComeAfterAllVehiclesInTheOrderWritten) {
  const LoadedScenario s =
      load(two_units +
           "all_vehicles = { mass = \"40 t\" }\n"
           "[[train.overrides]]\nunit_vehicle = 2\nmass = \"41 t\"\n"
           "[[train.overrides]]\nvehicle = 4\nmass = \"42 t\"\nwheelset.wheel.radius = \"0.4 m\"\n");
  EXPECT_EQ(masses(s), (std::vector<double>{40000, 41000, 40000, 42000}));
  EXPECT_DOUBLE_EQ(s.scenario.train.vehicles[3].wheelset.wheel.radius, 0.4);
  EXPECT_DOUBLE_EQ(s.scenario.train.vehicles[1].wheelset.wheel.radius, 0.42) << "the preset's value";
}

TEST(TrainOverrides, WorkWithAnExplicitVehicleList) {
  const LoadedScenario s = load(
      "[train]\nunits = 2\n"
      "[[train.vehicles]]\nname = \"A\"\n"
      "[[train.overrides]]\nvehicle = 2\nname = \"B\"\n");
  ASSERT_EQ(s.scenario.train.vehicles.size(), 2u);
  EXPECT_EQ(s.scenario.train.vehicles[0].name, "A");
  EXPECT_EQ(s.scenario.train.vehicles[1].name, "B");
}

// ---- ambiguous or wrong set-ups -------------------------------------------------

TEST(TrainOverrides, VehiclesNextToAPresetIsAnErrorThatPointsToOverrides) {
  const std::vector<InputProblem> problems =
      problems_of("[train]\npreset = \"class158-tare\"\n\n[[train.vehicles]]\nname = \"Solo\"\nmass = \"50 t\"\n");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].key, "train.vehicles");
  EXPECT_EQ(problems[0].line, 4);
  EXPECT_NE(problems[0].problem.find("train.preset"), std::string::npos) << problems[0].message();
  EXPECT_NE(problems[0].expected.find("[[train.overrides]]"), std::string::npos) << problems[0].message();
  EXPECT_NE(problems[0].expected.find("without a preset"), std::string::npos) << problems[0].message();
}

TEST(TrainOverrides, OneSelectorExactly) {
  for (const std::string& selectors : {std::string("vehicle = 1\nvehicle_name = \"DMS\"\n"),
                                       std::string("vehicle = 1\nunit_vehicle = 1\n"), std::string()}) {
    SCOPED_TRACE(selectors);
    const std::vector<InputProblem> problems =
        problems_of(two_units + "[[train.overrides]]\n" + selectors + "mass = \"40 t\"\n");
    ASSERT_EQ(problems.size(), 1u) << problems.front().message();
    EXPECT_EQ(problems[0].key, "train.overrides[0].vehicle");
    EXPECT_NE(problems[0].expected.find("exactly one selector"), std::string::npos) << problems[0].message();
    EXPECT_NE(problems[0].expected.find("unit_vehicle = N"), std::string::npos) << problems[0].message();
  }
}

TEST(TrainOverrides, SelectorThatPicksNoVehicle) {
  struct Case {
    std::string selector, key, value, expected;
  };
  for (const Case& c :
       {Case{"vehicle = 5", "train.overrides[0].vehicle", "5", "1 to 4"},
        Case{"unit_vehicle = 3", "train.overrides[0].unit_vehicle", "3", "1 to 2"},
        Case{"vehicle_name = \"DMX\"", "train.overrides[0].vehicle_name", "\"DMX\"", "\"DMSL\", \"DMS\""}}) {
    SCOPED_TRACE(c.selector);
    const std::vector<InputProblem> problems =
        problems_of(two_units + "\n[[train.overrides]]\n" + c.selector + "\nmass = \"40 t\"\n");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].key, c.key);
    EXPECT_EQ(problems[0].value, c.value);
    EXPECT_EQ(problems[0].line, 5) << "the override's table";
    EXPECT_EQ(problems[0].problem, "selects no vehicle");
    EXPECT_NE(problems[0].expected.find(c.expected), std::string::npos) << problems[0].message();
  }
}

TEST(TrainOverrides, OverrideThatChangesNothing) {
  const std::vector<InputProblem> problems = problems_of(two_units + "[[train.overrides]]\nvehicle = 1\n");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].expected.find("vehicle keys to change"), std::string::npos) << problems[0].message();
}

TEST(TrainOverrides, KeysOfAnOverrideAreCheckedLikeVehicleKeys) {
  const std::vector<InputProblem> problems = problems_of(two_units +
                                                         "[[train.overrides]]\n"
                                                         "unit_vehicle = 1\n"
                                                         "mas = \"40 t\"\n"
                                                         "sander = { wheelsets = [0] }\n");
  ASSERT_EQ(problems.size(), 2u);
  const InputProblem* unknown = testing::find_key(problems, "train.overrides[0].mas");
  ASSERT_NE(unknown, nullptr);
  EXPECT_EQ(unknown->line, 6);
  EXPECT_EQ(unknown->problem, "unknown key");
  for (const char* known : {"unit_vehicle", "vehicle_name", "mass", "sander"}) {
    EXPECT_NE(unknown->expected.find(known), std::string::npos) << known << ": " << unknown->expected;
  }
  const InputProblem* bad = testing::find_key(problems, "train.overrides[0].sander.wheelsets");
  ASSERT_NE(bad, nullptr) << "reported once, though it applies to two vehicles";
  EXPECT_EQ(bad->line, 7);
}

TEST(TrainOverrides, AllVehiclesMustBeATable) {
  const std::vector<InputProblem> problems = problems_of("[train]\npreset = \"class153\"\nall_vehicles = 3\n");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].key, "train.all_vehicles");
  EXPECT_EQ(problems[0].line, 3);
  EXPECT_NE(problems[0].expected.find("a table"), std::string::npos);
}

// ---- the field list names the set-up keys ---------------------------------------

TEST(TrainOverrides, ParameterReferenceListsTheSetUpKeysFromTheFieldList) {
  std::vector<std::string> keys;
  std::string preset_meaning;
  for (const ParamRow& r : parameter_reference()) {
    keys.push_back(r.path);
    if (r.path == "train.preset") preset_meaning = r.meaning;
  }
  for (const char* key : {"train.preset", "train.units", "train.all_vehicles", "train.overrides[].vehicle",
                          "train.overrides[].unit_vehicle", "train.overrides[].vehicle_name",
                          "train.overrides[].<vehicle key>", "train.vehicles[].mass", "train.davis.A"}) {
    EXPECT_EQ(std::count(keys.begin(), keys.end(), key), 1) << key;
  }
  for (const std::string& name : preset_names()) EXPECT_NE(preset_meaning.find(name), std::string::npos) << name;
}

}  // namespace
}  // namespace labrador::io
