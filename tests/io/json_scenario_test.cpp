// tests/io/json_scenario_test.cpp — one scenario, any syntax: TOML and JSON
// give the identical Model, the resolved echo in either syntax reads back to
// it, and JSON problems name the JSON path.
//
// The JSON of each scenario file is made here from the TOML by toml++ and
// nlohmann directly, not by labrador's own document code, so a fault of that
// code cannot hide in both sides of a comparison.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "io/embedded_files.hpp"
#include "io/input_error.hpp"
#include "io/scenario_loader.hpp"
#include "support/problems.hpp"

namespace labrador::io {
namespace {

using nlohmann::json;

json to_json(const toml::node& n) {
  if (const toml::table* t = n.as_table()) {
    json j = json::object();
    for (const auto& [key, value] : *t) j[std::string(key.str())] = to_json(value);
    return j;
  }
  if (const toml::array* a = n.as_array()) {
    json j = json::array();
    for (const toml::node& e : *a) j.push_back(to_json(e));
    return j;
  }
  if (const auto* b = n.as_boolean()) return b->get();
  if (const auto* i = n.as_integer()) return i->get();
  if (const auto* s = n.as_string()) return s->get();
  const double x = n.as_floating_point()->get();
  if (std::isinf(x)) return x < 0 ? "-inf" : "inf";
  return x;
}

json json_of(std::string_view toml_text) { return to_json(toml::parse(toml_text)); }

// Every scenario file of the library (scenarios/, presets included; the
// study files of scenarios/studies/ and the WSP test programmes of
// scenarios/wsp-tests/ are not scenarios).
std::vector<EmbeddedFile> scenario_files() {
  std::vector<EmbeddedFile> files;
  for (const EmbeddedFile& f : embedded_files()) {
    if (f.path.ends_with(".toml") && !f.path.starts_with("studies/") && !f.path.starts_with("wsp-tests/"))
      files.push_back(f);
  }
  return files;
}

TEST(JsonScenario, EveryScenarioFileGivesTheIdenticalModelFromTomlAndJson) {
  const std::vector<EmbeddedFile> files = scenario_files();
  ASSERT_GE(files.size(), 20u) << "the library should be embedded";
  for (const EmbeddedFile& f : files) {
    SCOPED_TRACE(std::string(f.path));
    const LoadedScenario from_toml = load_scenario_text(f.text, std::string(f.path));
    json j = json_of(f.text);
    const LoadedScenario from_json = load_scenario_json(j.dump(), std::string(f.path) + ".json");
    EXPECT_TRUE(from_json.model == from_toml.model);
    EXPECT_GT(from_json.model.wheelsets.size(), 0u);

    // The comparison sees a change: the same JSON, one value different.
    j["environment"]["initial_speed"] = from_toml.model.initial_speed + 1.0;
    EXPECT_FALSE(load_scenario_json(j.dump(), "changed.json").model == from_toml.model);
  }
}

TEST(JsonScenario, ModelComparisonSeesADifferenceDeepInside) {
  const LoadedScenario s =
      load_scenario_text(*find_embedded_file("library/class158-low-adhesion-wsp-sanding.toml"), "x");
  Model m = s.model;
  ASSERT_TRUE(m == s.model);
  m.wheelsets.back().friction_brake.dead_time += 1e-9;
  EXPECT_FALSE(m == s.model);
  m = s.model;
  ASSERT_FALSE(m.sanders.empty());
  m.sanders.back().params.wheelsets.push_back(2);
  EXPECT_FALSE(m == s.model);
  m = s.model;
  m.vehicles.back().wsp.enabled = !m.vehicles.back().wsp.enabled;
  EXPECT_FALSE(m == s.model);
}

TEST(JsonScenario, EchoesInTomlAndJsonReadBackToTheIdenticalModel) {
  for (const EmbeddedFile& f : scenario_files()) {
    SCOPED_TRACE(std::string(f.path));
    const LoadedScenario a = load_scenario_text(f.text, std::string(f.path));
    const std::string toml_echo = resolved_scenario_toml(a.scenario, a.source);
    const std::string json_echo = resolved_scenario_json(a.scenario);
    const LoadedScenario b = load_scenario_text(toml_echo, "echo.toml");
    const LoadedScenario c = load_scenario_json(json_echo, "echo.json");
    EXPECT_TRUE(b.model == a.model);
    EXPECT_TRUE(c.model == a.model);
    EXPECT_EQ(resolved_scenario_toml(b.scenario, a.source), toml_echo) << "the echo of the echo is the echo";
    EXPECT_EQ(resolved_scenario_json(c.scenario), json_echo);
  }
}

// The echo lists the Polach values of the built-in conditions a segment names
// (Polach 2005: dry μ0 = 0.55, wet μ0 = 0.30, docs/sources.md §2.2).
TEST(JsonScenario, EchoListsTheBuiltInConditionsItsSegmentsUse) {
  const LoadedScenario s =
      load_scenario_text(*find_embedded_file("library/class158-low-adhesion-wsp-sanding.toml"), "x");
  const json echo = json::parse(resolved_scenario_json(s.scenario));
  ASSERT_TRUE(echo["adhesion_conditions"].is_array());
  std::vector<std::string> names;
  for (const json& c : echo["adhesion_conditions"]) {
    names.push_back(c["name"]);
    if (c["name"] == "dry") {
      EXPECT_EQ(c["mu0"], 0.55);
      EXPECT_EQ(c["kS"], 0.40);
    }
    if (c["name"] == "wet") {
      EXPECT_EQ(c["mu0"], 0.30);
      EXPECT_EQ(c["B"], 0.20);
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"dry", "wet"}));
  const std::string toml_echo = resolved_scenario_toml(s.scenario, s.source);
  EXPECT_NE(toml_echo.find("name = 'wet'"), std::string::npos) << toml_echo;

  // A built-in listed with other values would silently change its meaning.
  json changed = echo;
  for (json& c : changed["adhesion_conditions"]) {
    if (c["name"] == "wet") c["mu0"] = 0.25;
  }
  try {
    load_scenario_json(changed.dump(), "changed.json");
    ADD_FAILURE() << "a changed built-in was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(e.problems()[0].key, "adhesion_conditions[1].name");
    EXPECT_NE(e.problems()[0].expected.find("a name other than the built-in \"wet\""), std::string::npos);
  }
}

TEST(JsonScenario, JsonAndTomlReadTheSameUnits) {
  const LoadedScenario s = load_scenario_json(R"({"environment": {"initial_speed": "90 mph"},
      "train": {"preset": "class158-tare", "units": 2, "all_vehicles": {"wsp": {"enabled": true}}}})",
                                              "s.json");
  EXPECT_DOUBLE_EQ(s.model.initial_speed, 90 * 0.44704);
  EXPECT_EQ(s.model.vehicles.size(), 4u);
  EXPECT_TRUE(s.model.vehicles[3].wsp.enabled);
}

// ---- problems name the JSON path ------------------------------------------------

std::vector<InputProblem> json_problems(const std::string& text) {
  return testing::problems_of([](const std::string& t) { load_scenario_json(t, "bad.json"); }, text);
}

using testing::find_key;

TEST(JsonScenario, ProblemsDeepInsideAVehicleNameTheJsonPath) {
  const std::vector<InputProblem> problems = json_problems(R"({
    "train": {"vehicles": [
      {"name": "A"},
      {"mass": true, "length": "22 parsecs", "spacing": "-1 m",
       "wheelset": {"wheel": {"radiuss": 0.4}}}
    ]}
  })");
  ASSERT_EQ(problems.size(), 4u);
  const InputProblem* type = find_key(problems, "train.vehicles[1].mass");
  const InputProblem* unit = find_key(problems, "train.vehicles[1].length");
  const InputProblem* bound = find_key(problems, "train.vehicles[1].spacing");
  const InputProblem* unknown = find_key(problems, "train.vehicles[1].wheelset.wheel.radiuss");
  ASSERT_NE(type, nullptr);
  ASSERT_NE(unit, nullptr);
  ASSERT_NE(bound, nullptr);
  ASSERT_NE(unknown, nullptr);
  EXPECT_EQ(type->value, "true");
  EXPECT_NE(type->expected.find("a mass"), std::string::npos) << type->expected;
  EXPECT_NE(unit->expected.find("unknown unit \"parsecs\""), std::string::npos) << unit->expected;
  EXPECT_NE(bound->expected.find("≥ 0 m"), std::string::npos) << bound->expected;
  EXPECT_EQ(unknown->problem, "unknown key");
  EXPECT_NE(unknown->expected.find("radius"), std::string::npos) << unknown->expected;
  for (const InputProblem& p : problems) {
    EXPECT_EQ(p.file, "bad.json");
    EXPECT_EQ(p.line, 0) << "JSON values carry no line; the path says where";
    EXPECT_EQ(p.message().rfind("bad.json: '" + p.key + "'", 0), 0u) << p.message();
  }
}

TEST(JsonScenario, SemanticProblemNamesTheJsonPath) {
  const std::vector<InputProblem> problems =
      json_problems(R"({"train": {"preset": "class153"}, "environment": {"adhesion": [
      {"to": "300 m"}, {"from": "350 m", "condition": "wet"}]}})");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].key, "environment.adhesion[1].from");
  EXPECT_EQ(problems[0].value, "\"350 m\"");
}

TEST(JsonScenario, SyntaxErrorReportsItsLineAndColumn) {
  const std::vector<InputProblem> problems = json_problems("{\n  \"name\": \"x\",\n  \"train\": {,}\n}\n");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].line, 3);
  EXPECT_EQ(problems[0].column, 13);
  EXPECT_NE(problems[0].problem.find("JSON syntax error"), std::string::npos);
}

TEST(JsonScenario, WrongKindsOfJsonValues) {
  const std::vector<InputProblem> problems = json_problems(
      R"({"name": null, "train": [], "environment": {"adhesion": {"to": 3}}, "simulation": {"outputs": "speed"}})");
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_NE(find_key(problems, "name"), nullptr);
  EXPECT_NE(find_key(problems, "train"), nullptr);
  EXPECT_NE(find_key(problems, "environment.adhesion"), nullptr);
  EXPECT_NE(find_key(problems, "simulation.outputs"), nullptr);
}

}  // namespace
}  // namespace labrador::io
