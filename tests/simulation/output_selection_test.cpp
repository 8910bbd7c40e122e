// tests/simulation/output_selection_test.cpp — simulation.outputs patterns:
// what each form selects on a 2-car train (8 wheelsets, 4 per car), the order
// of the columns, and the errors for what the train does not have.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "simulation/signals.hpp"
#include "support/scenarios.hpp"

namespace labrador {
namespace {

std::string scenario_with_outputs(const std::string& outputs) {
  return "[train]\npreset = \"class158-tare\"\n[simulation]\noutputs = " + outputs + "\n";
}

std::vector<std::string> selected(const std::string& outputs) {
  std::vector<std::string> names;
  for (const Column& c : testing::load(scenario_with_outputs(outputs)).model.outputs) names.push_back(c.name);
  return names;
}

std::vector<std::string> places(const std::string& prefix, int first, int last, const std::string& signal) {
  std::vector<std::string> names;
  for (int i = first; i <= last; ++i) names.push_back(prefix + std::to_string(i) + "." + signal);
  return names;
}

std::size_t count_scope(SignalScope scope) {
  std::size_t n = 0;
  for (const Signal& s : signals()) n += s.scope == scope ? 1 : 0;
  return n;
}

TEST(OutputSelection, StarSelectsEverySignalEverywhereAndEmptyAllButTheValvesNotFitted) {
  const std::vector<std::string> all = selected("[\"*\"]");
  const std::size_t expected =
      count_scope(SignalScope::train) + 2 * count_scope(SignalScope::vehicle) + 8 * count_scope(SignalScope::wheelset);
  EXPECT_EQ(all.size(), expected);
  EXPECT_EQ(selected("[\"*\", \"speed\", \"ws*.*\"]"), all) << "each column once";
  // Without wsp.valves the default leaves out the valve pair, cylinder and reservoir.
  const std::vector<std::string> default_columns = selected("[]");
  EXPECT_EQ(default_columns.size(), expected - 2 - 2 * 8);
  for (const std::string& c : default_columns) {
    EXPECT_EQ(c.find("cylinder_pressure"), std::string::npos) << c;
    EXPECT_EQ(c.find("wsp_valve"), std::string::npos) << c;
    EXPECT_EQ(c.find("reservoir_pressure"), std::string::npos) << c;
  }
}

TEST(OutputSelection, FamiliesSelectEveryPlace) {
  EXPECT_EQ(selected("[\"speed\"]"), std::vector<std::string>{"speed"});
  EXPECT_EQ(selected("[\"creepage\"]"), places("ws", 1, 8, "creepage"));
  EXPECT_EQ(selected("[\"gradient\"]"), places("veh", 1, 2, "gradient"));
}

TEST(OutputSelection, WheelsetsByNumberRangeAndStar) {
  EXPECT_EQ(selected("[\"ws3.creepage\"]"), std::vector<std::string>{"ws3.creepage"});
  EXPECT_EQ(selected("[\"ws3-6.adhesion\"]"), places("ws", 3, 6, "adhesion"));
  EXPECT_EQ(selected("[\"ws8-8.locked\"]"), std::vector<std::string>{"ws8.locked"});
  EXPECT_EQ(selected("[\"ws*.creepage\"]"), places("ws", 1, 8, "creepage"));
}

TEST(OutputSelection, EverySignalOfOneWheelset) {
  const std::vector<std::string> names = selected("[\"ws2.*\"]");
  std::vector<std::string> expected;
  for (const Signal& s : signals()) {
    if (s.scope == SignalScope::wheelset) expected.push_back("ws2." + std::string(s.name));
  }
  EXPECT_EQ(names, expected);
}

TEST(OutputSelection, AVehicleHoldsItsWheelsets) {
  EXPECT_EQ(selected("[\"veh2.creepage\"]"), places("ws", 5, 8, "creepage"));
  EXPECT_EQ(selected("[\"veh1-2.gradient\"]"), places("veh", 1, 2, "gradient"));
  const std::vector<std::string> names = selected("[\"veh2.*\"]");
  std::vector<std::string> expected;
  for (const Signal& s : signals()) {
    if (s.scope == SignalScope::vehicle) expected.push_back("veh2." + std::string(s.name));
    if (s.scope == SignalScope::wheelset) {
      for (const std::string& n : places("ws", 5, 8, std::string(s.name))) expected.push_back(n);
    }
  }
  EXPECT_EQ(names, expected);
}

TEST(OutputSelection, ColumnsFollowTheSignalTableNotThePatterns) {
  std::vector<std::string> expected{"speed"};
  for (const std::string& n : places("ws", 1, 8, "creepage")) expected.push_back(n);
  EXPECT_EQ(selected("[\"ws2.creepage\", \"creepage\", \"speed\", \"ws1.creepage\"]"), expected);
}

TEST(OutputSelection, ColumnsNameTheirSignalAndPlace) {
  const Model m = testing::load(scenario_with_outputs("[\"ws6.creepage\", \"veh2.gradient\"]")).model;
  ASSERT_EQ(m.outputs.size(), 2u);
  EXPECT_EQ(m.outputs[0].signal, find_signal("gradient"));
  EXPECT_EQ(m.outputs[0].index, 1u);
  EXPECT_EQ(m.outputs[1].signal, find_signal("creepage"));
  EXPECT_EQ(m.outputs[1].index, 5u);
}

struct BadPattern {
  std::string pattern;
  std::vector<std::string> expected;  // fragments of the message
};

class OutputSelectionError : public ::testing::TestWithParam<BadPattern> {};

TEST_P(OutputSelectionError, NamesThePatternAndWhatExists) {
  const BadPattern& c = GetParam();
  try {
    testing::load(scenario_with_outputs("[\"speed\", \"" + c.pattern + "\"]"));
    FAIL() << c.pattern << " was accepted";
  } catch (const io::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("simulation.outputs[1]"), std::string::npos) << message;
    EXPECT_NE(message.find("got \"" + c.pattern + "\""), std::string::npos) << message;
    for (const std::string& f : c.expected) EXPECT_NE(message.find(f), std::string::npos) << f << "\n" << message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Patterns, OutputSelectionError,
    ::testing::Values(BadPattern{"creep", {"a signal name", "creepage", "wheelset:"}},
                      BadPattern{"ws1.creep", {"a signal name", "creepage"}},
                      BadPattern{"ws9.creepage", {"ws1 to ws8"}}, BadPattern{"ws7-9.creepage", {"ws1 to ws8"}},
                      BadPattern{"veh3.gradient", {"veh1 to veh2"}},
                      BadPattern{"ws0.creepage", {"PLACE.SIGNAL", "numbered from 1"}},
                      BadPattern{"ws5-3.creepage", {"PLACE.SIGNAL", "N ≤ M"}},
                      BadPattern{"ws.creepage", {"PLACE.SIGNAL"}}, BadPattern{"ws3-.creepage", {"PLACE.SIGNAL"}},
                      BadPattern{"wheel3.creepage", {"PLACE.SIGNAL"}}, BadPattern{"ws3.", {"PLACE.SIGNAL"}},
                      BadPattern{"", {"PLACE.SIGNAL"}},
                      BadPattern{"ws1.speed", {"speed is a train signal", "write \"speed\""}},
                      BadPattern{"ws1.gradient", {"gradient is a vehicle signal", "veh1.gradient"}}),
    [](const ::testing::TestParamInfo<BadPattern>& p) { return "case" + std::to_string(p.index); });

}  // namespace
}  // namespace labrador
