// tests/support/scenarios.hpp — scenarios for tests, written as TOML the way
// a user would, so that tests exercise the real loader and compiler.
#pragma once

#include <string>

#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"

namespace labrador::testing {

inline io::LoadedScenario load(const std::string& text) { return io::load_scenario_text(text, "test.toml"); }

// One 38.5 t car, four wheelsets, no drag and an instantaneous brake; `wheel`
// is the wheel table ("inertia = 0": J → 0); `rest` adds tables after it.
inline std::string ideal_car(const std::string& wheel, const std::string& rest) {
  return "name = \"ideal car\"\n"
         "[train]\n"
         "rotating_mass_in_demand = false\n"
         "[[train.vehicles]]\n"
         "mass = \"38.5 t\"\n"
         "wheelset.wheel = { " +
         wheel +
         " }\n"
         "wheelset.friction_brake = { dead_time = 0, apply_time_constant = 0, release_time_constant = 0 }\n" +
         rest;
}

inline double stopping_distance(const io::LoadedScenario& s, const RunResult& r) {
  return labrador::stopping_distance(s.model, r);
}

}  // namespace labrador::testing
