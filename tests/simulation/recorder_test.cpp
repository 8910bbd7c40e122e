// tests/simulation/recorder_test.cpp — the recorder reads plain-field signals
// through pointers resolved once (signals.hpp, SignalField): each column must
// read its own field at its own place, in the State and StepOutputs it is
// given, at every sample of a run.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "simulation/recorder.hpp"
#include "simulation/simulation.hpp"
#include "support/scenarios.hpp"

namespace labrador {
namespace {

// Every signal that is a plain field, and that field, written out here
// independently of the signal table.
using Slot = double& (*)(State&, StepOutputs&, std::size_t);
const std::map<std::string, Slot> plain_fields = {
    {"position", [](State& s, StepOutputs&, std::size_t) -> double& { return s.position; }},
    {"speed", [](State& s, StepOutputs&, std::size_t) -> double& { return s.speed; }},
    {"acceleration", [](State&, StepOutputs& o, std::size_t) -> double& { return o.acceleration; }},
    {"brake_demand", [](State&, StepOutputs& o, std::size_t) -> double& { return o.brake_demand; }},
    {"drag", [](State&, StepOutputs& o, std::size_t) -> double& { return o.drag; }},
    {"gradient_force", [](State&, StepOutputs& o, std::size_t) -> double& { return o.gradient_force; }},
    {"gradient", [](State&, StepOutputs& o, std::size_t i) -> double& { return o.vehicle_gradient[i]; }},
    {"reference_speed", [](State& s, StepOutputs&, std::size_t i) -> double& { return s.reference_speed[i]; }},
    {"brake_force_demand", [](State&, StepOutputs& o, std::size_t i) -> double& { return o.vehicle_demand[i]; }},
    {"wheel_rail_force",
     [](State&, StepOutputs& o, std::size_t j) -> double& { return o.wheelsets[j].wheel_rail_force; }},
    {"angular_speed", [](State& s, StepOutputs&, std::size_t j) -> double& { return s.wheelsets[j].angular_speed; }},
    {"wheel_load", [](State&, StepOutputs& o, std::size_t j) -> double& { return o.wheel_load[j]; }},
    {"adhesion", [](State&, StepOutputs& o, std::size_t j) -> double& { return o.adhesion_in[j]; }},
    {"adhesion_out", [](State&, StepOutputs& o, std::size_t j) -> double& { return o.adhesion_out[j]; }},
    {"force_per_load", [](State&, StepOutputs& o, std::size_t j) -> double& { return o.wheelsets[j].adhesion; }},
    {"friction_coefficient",
     [](State&, StepOutputs& o, std::size_t j) -> double& { return o.wheelsets[j].friction_coefficient; }},
    {"creepage", [](State&, StepOutputs& o, std::size_t j) -> double& { return o.wheelsets[j].creepage; }},
    {"wsp_slide", [](State&, StepOutputs& o, std::size_t j) -> double& { return o.wsp_slide[j]; }},
    {"cylinder_pressure", [](State&, StepOutputs& o, std::size_t j) -> double& { return o.cylinder_pressure[j]; }},
    {"sand_boost", [](State&, StepOutputs& o, std::size_t j) -> double& { return o.sand_boost[j]; }},
    {"temperature_rise",
     [](State&, StepOutputs& o, std::size_t j) -> double& { return o.wheelsets[j].temperature_rise; }},
    {"friction_brake_demand",
     [](State&, StepOutputs& o, std::size_t j) -> double& { return o.friction_force_demand[j]; }},
    {"dynamic_brake_demand",
     [](State&, StepOutputs& o, std::size_t j) -> double& { return o.dynamic_force_demand[j]; }},
    {"friction_brake_torque",
     [](State&, StepOutputs& o, std::size_t j) -> double& { return o.wheelsets[j].friction_torque; }},
    {"dynamic_brake_torque",
     [](State&, StepOutputs& o, std::size_t j) -> double& { return o.wheelsets[j].dynamic_torque; }},
};

// A 2-car train (2 vehicles, 8 wheelsets) recording every signal everywhere.
Model two_car_model() {
  return testing::load("[train]\npreset = \"class158-tare\"\n[simulation]\noutputs = []\n").model;
}

// Gives every plain field at every place a value of its own: a column that
// read another field, or another place, would read another value.
void fill_distinct(const Model& m, double offset, State& s, StepOutputs& o) {
  double k = offset;
  for (const Column& c : m.outputs) {
    const auto f = plain_fields.find(std::string(c.signal->name));
    if (f == plain_fields.end()) continue;
    k += 1.0;
    f->second(s, o, c.index) = k;
  }
}

TEST(Recorder, PlainSignalsAreExactlyTheListedFields) {
  std::set<std::string> with_field;
  for (const Signal& s : signals()) {
    if (s.field != nullptr) with_field.insert(std::string(s.name));
  }
  std::set<std::string> listed;
  for (const auto& [name, slot] : plain_fields) listed.insert(name);
  EXPECT_EQ(with_field, listed);
}

TEST(Recorder, EachColumnReadsItsOwnFieldAtItsOwnPlace) {
  const Model m = two_car_model();
  ASSERT_EQ(m.vehicles.size(), 2u);
  ASSERT_EQ(m.wheelsets.size(), 8u);
  State s = initial_state(m);
  StepOutputs o = make_step_outputs(m);
  fill_distinct(m, 0.0, s, o);
  Recorder rec(m);
  rec.sample(m, s, o);
  ASSERT_EQ(rec.rows(), 1u);
  for (std::size_t c = 0; c < m.outputs.size(); ++c) {
    const Column& col = m.outputs[c];
    const double recorded = rec.value(0, c);
    EXPECT_EQ(recorded, col.signal->value(m, s, o, col.index)) << col.name;
    if (const auto f = plain_fields.find(std::string(col.signal->name)); f != plain_fields.end()) {
      EXPECT_EQ(recorded, f->second(s, o, col.index)) << col.name;
    }
  }
}

// The row value() gives for `s` and `o`, column by column.
std::vector<double> signal_values(const Model& m, const State& s, const StepOutputs& o) {
  std::vector<double> row;
  for (const Column& c : m.outputs) row.push_back(c.signal->value(m, s, o, c.index));
  return row;
}

std::vector<double> recorded_row(const Recorder& rec, std::size_t r) {
  const std::span<const double> row = rec.row(r);
  return {row.begin() + 1, row.end()};
}

TEST(Recorder, ReadsTheStateItIsGivenAtEachSample) {
  const Model m = two_car_model();
  State s1 = initial_state(m);
  State s2 = initial_state(m);
  StepOutputs o1 = make_step_outputs(m);
  StepOutputs o2 = make_step_outputs(m);
  fill_distinct(m, 0.0, s1, o1);
  fill_distinct(m, 1e6, s2, o2);
  Recorder rec(m);
  std::vector<std::vector<double>> expected;
  rec.sample(m, s1, o1);
  expected.push_back(signal_values(m, s1, o1));
  rec.sample(m, s2, o2);
  expected.push_back(signal_values(m, s2, o2));
  fill_distinct(m, 2e6, s1, o1);  // the values change between samples; the objects stay
  rec.sample(m, s1, o1);
  expected.push_back(signal_values(m, s1, o1));
  ASSERT_EQ(rec.rows(), expected.size());
  for (std::size_t r = 0; r < expected.size(); ++r) EXPECT_EQ(recorded_row(rec, r), expected[r]) << "row " << r;
}

TEST(Recorder, EveryRowOfARunIsTheSignalsAtThatStep) {
  const Model m = two_car_model();
  Simulation sim(m);
  std::size_t rows_checked = 0;
  do {
    const Recorder& rec = *sim.progress().recording;
    if (rec.rows() == rows_checked) continue;
    ASSERT_EQ(rec.rows(), rows_checked + 1);
    EXPECT_EQ(rec.time(rows_checked), sim.state().time);
    ASSERT_EQ(recorded_row(rec, rows_checked), signal_values(m, sim.state(), sim.outputs()))
        << "at t = " << sim.state().time;
    ++rows_checked;
  } while (sim.step() || rows_checked < sim.progress().recording->rows());
  EXPECT_GT(rows_checked, 100u);
}

// Computed signals are read a signal at a time (Signal::values): a selection
// that mixes them with plain ones, places out of order and one signal in
// several places still puts each value in its own column.
TEST(Recorder, ComputedColumnsLandInTheirOwnColumnsInAnyOrder) {
  const Model m = testing::load(
                      "[train]\npreset = \"class158-tare\"\n[simulation]\noutputs = [\"ws3.locked\", \"speed\", "
                      "\"ws1.locked\", \"ws2.wsp_status\", \"ws5.creepage\", \"ws1.wsp_status\", "
                      "\"ws8.contact_temperature\", \"ws7.locked\"]\n")
                      .model;
  ASSERT_EQ(m.outputs.size(), 8u);
  Simulation sim(m);
  std::size_t rows_checked = 0;
  bool saw_lock = false;
  do {
    const Recorder& rec = *sim.progress().recording;
    for (; rows_checked < rec.rows(); ++rows_checked) {
      ASSERT_EQ(recorded_row(rec, rows_checked), signal_values(m, sim.state(), sim.outputs()))
          << "at t = " << sim.state().time;
      saw_lock = saw_lock || rec.value(rows_checked, 0) != rec.value(rows_checked, 2);
    }
  } while (sim.step() || rows_checked < sim.progress().recording->rows());
  EXPECT_GT(rows_checked, 100u);
  // A lock on one wheelset and not another at some sample: the two columns
  // of `locked` were told apart, not both filled from one place.
  EXPECT_TRUE(saw_lock);
}

}  // namespace
}  // namespace labrador
