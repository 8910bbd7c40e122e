// A study's run records only what its summary reads of the time series
// (studies/study_run.cpp): its measures must be, bit for bit, those of the
// same scenario run with every output recorded and summarised.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "simulation/run.hpp"
#include "simulation/summary.hpp"
#include "studies/study_run.hpp"
#include "studies/summary_measures.hpp"

namespace labrador::studies {
namespace {

// Run 1 of `study` as the study makes it, and as a plain run of its scenario.
void expect_measures_of_the_whole_run(const std::string& study) {
  const StudySpec spec = read_study_text(study, "s.toml");
  const BaseScenario base = find_base_scenario(spec.base, ".");
  const std::vector<io::Node> inputs = study_values(spec).front();
  const StudyRow row = run_of_study(spec, base, inputs, 0);
  const io::LoadedScenario loaded = load_run(spec, base, inputs, 0);
  const std::vector<double> whole = measure_values(summarise(loaded.model, run(loaded.model)));
  const std::vector<std::string> names = measure_names();
  ASSERT_EQ(row.values.size(), whole.size());
  for (std::size_t k = 0; k < whole.size(); ++k) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(row.values[k]), std::bit_cast<std::uint64_t>(whole[k]))
        << names[k] << ": " << row.values[k] << " against " << whole[k];
  }
}

double utilisation_of(const std::string& study) {
  const StudySpec spec = read_study_text(study, "s.toml");
  const StudyRow row = run_of_study(spec, find_base_scenario(spec.base, "."), study_values(spec).front(), 0);
  const std::vector<std::string> names = measure_names();
  return row
      .values[static_cast<std::size_t>(std::find(names.begin(), names.end(), "adhesion_utilisation") - names.begin())];
}

const std::string wet_default =
    "base = \"default\"\nkind = \"grid\"\n[[vary]]\nkey = \"environment.adhesion[1].mu0\"\nvalues = [0.05]\n";

TEST(StudyRun, ARunsMeasuresAreThoseOfItsScenarioRecordedWhole) {
  expect_measures_of_the_whole_run(wet_default);
  EXPECT_FALSE(std::isnan(utilisation_of(wet_default)));
}

TEST(StudyRun, AScenarioThatDropsASignalTheUtilisationReadsHasNone) {
  const std::string dropped = "[set]\n\"simulation.outputs\" = [\"speed\", \"position\", \"wheel_rail_force\"]\n";
  expect_measures_of_the_whole_run(wet_default + dropped);
  EXPECT_TRUE(std::isnan(utilisation_of(wet_default + dropped)));
}

}  // namespace
}  // namespace labrador::studies
