// Calibration studies: μ0 recovered from a noisy "measured" stop made by the
// simulator itself at a known μ0, and the measured CSV's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <fmt/format.h>

#include "io/input_error.hpp"
#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"
#include "studies/calibration.hpp"
#include "studies/sampling.hpp"

namespace labrador::studies {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("labrador-calibration-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(p) << text;
  return p;
}

constexpr std::string_view study = R"(
base = "class158-low-adhesion-no-wsp"
kind = "calibration"
measured = "measured.csv"
time_column = "t"
[[vary]]
key = "environment.adhesion[1].mu0"
min = 0.02
max = 0.2
start = 0.12
[[signal]]
column = "v"
simulated = "speed"
sigma = 0.05
)";

// The "measured" run: the Class 158 stop without WSP at μ0 = 0.07, its
// speed every second with Gaussian noise of 0.05 m/s from a fixed seed.
TEST(Calibration, RecoversMu0FromANoisyMeasuredStop) {
  const StudySpec spec = read_study_text(study, "study.toml");
  const BaseScenario base = find_base_scenario(spec.base, ".");
  io::Node doc = base.document;
  io::assign(doc, io::parse_assignment("environment.adhesion[1].mu0=0.07", "test"));
  const io::LoadedScenario truth = io::load_scenario_document(doc, base.source);
  const RunResult run = labrador::run(truth.model);
  const Recorder& rec = *run.recording;
  const std::size_t speed = *rec.find_column("speed");
  std::string csv = "t,v\n";
  for (std::size_t row = 0, k = 0; row < rec.rows(); ++row) {
    if (std::abs(rec.time(row) - static_cast<double>(k)) > 1e-6) continue;
    const double noise = 0.05 * normal_quantile(uniform01(42, k, 0));
    csv += fmt::format("{},{}\n", static_cast<double>(k), rec.value(row, speed) + noise);
    ++k;
  }
  const fs::path file = temp_file("measured.csv", csv);
  const MeasuredRun measured = read_measured_run(file, spec.calibration);
  fs::remove(file);
  ASSERT_GT(measured.time.size(), 40u);

  const CalibrationResult r = calibrate(spec, base, measured, 2);
  EXPECT_NEAR(r.fitted[0], 0.07, 0.005);
  // The uncertainty is the noise's: a standard error well under the tolerance,
  // and a residual RMS of about the noise's 0.05 m/s.
  EXPECT_GT(r.standard_error[0], 0.0);
  EXPECT_LT(r.standard_error[0], 0.002);
  EXPECT_NEAR(r.rms[0], 0.05, 0.015);
  EXPECT_NEAR(r.residual_variance, 1.0, 0.5);
  ASSERT_EQ(r.simulated.size(), 1u);
  EXPECT_EQ(r.simulated[0].size(), measured.time.size());
}

TEST(Calibration, MeasuredCsvErrorsNameFileLineAndColumn) {
  const StudySpec spec = read_study_text(study, "study.toml");
  const auto error_of = [&spec](const std::string& csv) {
    const fs::path file = temp_file("bad.csv", csv);
    std::string what;
    try {
      read_measured_run(file, spec.calibration);
    } catch (const io::InputError& e) {
      what = e.what();
    }
    fs::remove(file);
    return what;
  };
  const std::string column = error_of("t,speed\n0,1\n");
  EXPECT_NE(column.find("'signal.column' = \"v\""), std::string::npos) << column;
  const std::string number = error_of("t,v\n0,1\n1,fast\n");
  EXPECT_NE(number.find(":3"), std::string::npos) << number;
  EXPECT_NE(number.find("\"fast\""), std::string::npos) << number;
  EXPECT_NE(error_of("t,v\n1,1\n0,1\n").find("times that increase"), std::string::npos);
}

TEST(Calibration, StudyFileNeedsAMeasuredRunAndSignals) {
  const std::string head =
      "base = \"default\"\nkind = \"calibration\"\n[[vary]]\nkey = \"environment.adhesion[0].mu0\"\n"
      "min = 0.02\nmax = 0.2\n";
  std::string what;
  try {
    read_study_text(head, "study.toml");
  } catch (const io::InputError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("'measured'"), std::string::npos) << what;
  EXPECT_NE(what.find("'signal'"), std::string::npos) << what;
}

}  // namespace
}  // namespace labrador::studies
