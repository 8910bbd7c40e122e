// tests/cli/run_outputs_test.cpp — what `labrador run` writes, through the real
// command line: the time series, the summary and the resolved scenario, their
// consistency with one another, and that the resolved scenario reproduces the
// run bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

constexpr double mph = 0.44704;               // m/s, by definition
constexpr std::size_t default_wheelsets = 8;  // class158-tare: 2 vehicles × 4

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;

  [[nodiscard]] std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    ADD_FAILURE() << "no column \"" << name << "\"";
    return 0;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

// Every cell must be a whole number as std::strtod reads it.
Csv read_csv(const fs::path& p) {
  Csv csv;
  std::istringstream in(read_text(p));
  std::string line;
  if (!std::getline(in, line)) {
    ADD_FAILURE() << p << " is empty";
    return csv;
  }
  csv.header = split(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& cell : split(line)) {
      char* end = nullptr;
      errno = 0;
      const double x = std::strtod(cell.c_str(), &end);
      EXPECT_TRUE(end == cell.c_str() + cell.size() && errno == 0 && !cell.empty())
          << "unreadable cell \"" << cell << "\" in " << p;
      row.push_back(x);
    }
    EXPECT_EQ(row.size(), csv.header.size()) << "row " << csv.rows.size() + 1 << " of " << p;
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

// Without the "# Source:" comment, which names the file the run was read from.
std::string without_source_line(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# Source:", 0) == 0) continue;
    out += line;
    out += '\n';
  }
  return out;
}

class CliRunOutputs : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    if (HasFatalFailure()) return;
    out_ = work() / "default";
    const CommandResult r = labrador("run -q -o " + quoted(out_.string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  fs::path out_;
};

TEST_F(CliRunOutputs, WritesTheFourFilesAndNothingElse) {
  EXPECT_EQ(entries(out_), (std::set<std::string>{".labrador-manifest", "events.csv", "scenario.resolved.toml",
                                                  "summary.json", "timeseries.csv"}));
  EXPECT_EQ(entries(work()), std::set<std::string>{"default"}) << "no temporary directory may be left";
}

TEST_F(CliRunOutputs, TimeSeriesHasNamedColumnsAndRunsFromInitialSpeedToStandstill) {
  const Csv csv = read_csv(out_ / "timeseries.csv");
  ASSERT_FALSE(csv.header.empty());
  EXPECT_EQ(csv.header.front(), "time [s]");
  for (std::size_t j = 1; j <= default_wheelsets; ++j) {
    const std::string name = "ws" + std::to_string(j) + ".creepage [1]";
    EXPECT_EQ(std::count(csv.header.begin(), csv.header.end(), name), 1) << name;
  }
  const std::string ninth = "ws" + std::to_string(default_wheelsets + 1) + ".creepage [1]";
  EXPECT_EQ(std::count(csv.header.begin(), csv.header.end(), ninth), 0) << "only 8 wheelsets";
  ASSERT_GE(csv.rows.size(), 2u);

  const std::size_t speed = csv.column("speed [m/s]");
  const std::size_t position = csv.column("position [m]");
  for (std::size_t i = 1; i < csv.rows.size(); ++i) {
    ASSERT_GT(csv.rows[i][0], csv.rows[i - 1][0]) << "time not strictly increasing at row " << i + 1;
    EXPECT_GE(csv.rows[i][position], csv.rows[i - 1][position]) << "the train never moves backwards, row " << i + 1;
  }
  EXPECT_EQ(csv.rows.front()[0], 0.0);
  EXPECT_DOUBLE_EQ(csv.rows.front()[speed], 90.0 * mph);
  EXPECT_EQ(csv.rows.back()[speed], 0.0);
  for (std::size_t i = 0; i + 1 < csv.rows.size(); ++i) {
    EXPECT_GT(csv.rows[i][speed], 0.0) << "standstill only in the last row, row " << i + 1;
  }
}

TEST_F(CliRunOutputs, SummaryAgreesWithTheTimeSeries) {
  const Csv csv = read_csv(out_ / "timeseries.csv");
  ASSERT_GE(csv.rows.size(), 2u);
  const nlohmann::json s = nlohmann::json::parse(read_text(out_ / "summary.json"));

  EXPECT_EQ(s.at("stopped"), true);
  EXPECT_EQ(s.at("end"), "standstill");
  EXPECT_DOUBLE_EQ(s.at("initial_speed_m_s").get<double>(), 90.0 * mph);
  EXPECT_EQ(s.at("final_speed_m_s").get<double>(), 0.0);

  const std::size_t position = csv.column("position [m]");
  const double travelled = csv.rows.back()[position] - csv.rows.front()[position];
  EXPECT_GT(travelled, 0.0);
  EXPECT_NEAR(s.at("stopping_distance_m").get<double>(), travelled, 1e-9);
  EXPECT_NEAR(s.at("stopping_time_s").get<double>(), csv.rows.back()[0] - csv.rows.front()[0], 1e-9);

  const nlohmann::json& ws = s.at("wheelsets");
  ASSERT_EQ(ws.size(), default_wheelsets);
  for (std::size_t j = 0; j < ws.size(); ++j) {
    EXPECT_EQ(ws[j].at("wheelset").get<std::size_t>(), j + 1);
    EXPECT_EQ(ws[j].at("vehicle").get<std::size_t>(), j < 4 ? 1u : 2u) << "4 wheelsets per vehicle";
    // Its largest creepage is the largest value of its column.
    const std::size_t c = csv.column("ws" + std::to_string(j + 1) + ".creepage [1]");
    double max_creepage = 0.0;
    for (const std::vector<double>& row : csv.rows) max_creepage = std::max(max_creepage, std::abs(row[c]));
    EXPECT_GE(ws[j].at("max_creepage").get<double>(), max_creepage * (1.0 - 1e-12)) << "wheelset " << j + 1;
  }

  const nlohmann::json& e = s.at("energy_J");
  const double initial = e.at("initial_kinetic").get<double>();
  // ½ M v² of the 77 t train alone is a lower bound (rotating mass adds to it).
  EXPECT_GT(initial, 0.5 * 77000.0 * 90.0 * mph * 90.0 * mph);
  EXPECT_LT(std::abs(e.at("balance_residual").get<double>()) / initial, 0.005);
}

TEST_F(CliRunOutputs, ResolvedScenarioReproducesTheRunBitForBit) {
  const fs::path again = work() / "again";
  const CommandResult r =
      labrador("run -q " + quoted((out_ / "scenario.resolved.toml").string()) + " -o " + quoted(again.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;

  EXPECT_TRUE(read_text(again / "timeseries.csv") == read_text(out_ / "timeseries.csv"))
      << "timeseries.csv differs between the run and the run of its resolved scenario";

  nlohmann::json first = nlohmann::json::parse(read_text(out_ / "summary.json"));
  nlohmann::json second = nlohmann::json::parse(read_text(again / "summary.json"));
  EXPECT_NE(first.at("source"), second.at("source")) << "source names where each run was read from";
  first.erase("source");
  second.erase("source");
  EXPECT_EQ(first.dump(2), second.dump(2));

  // The echo of the echo is the echo: nothing is lost or changed on reading it.
  EXPECT_EQ(without_source_line(read_text(again / "scenario.resolved.toml")),
            without_source_line(read_text(out_ / "scenario.resolved.toml")));
}

using CliRunOutputSelection = CliTest;

TEST_F(CliRunOutputSelection, OnlyTheSelectedSignalsAreRecorded) {
  const fs::path file = scenario("selected.toml",
                                 "[train]\n"
                                 "preset = \"class158-tare\"\n"
                                 "\n"
                                 "[simulation]\n"
                                 "outputs = [\"speed\", \"creepage\"]\n");
  const fs::path out = work() / "selected";
  const CommandResult r = labrador("run -q " + quoted(file.string()) + " -o " + quoted(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const Csv csv = read_csv(out / "timeseries.csv");
  std::vector<std::string> expected{"time [s]", "speed [m/s]"};
  for (std::size_t j = 1; j <= default_wheelsets; ++j) expected.push_back("ws" + std::to_string(j) + ".creepage [1]");
  EXPECT_EQ(csv.header, expected);
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_EQ(csv.rows.back()[1], 0.0) << "the run still ends at standstill";
}

// Eq. (14) gives a rise above the rail: the absolute contact temperature is
// the rail temperature plus that rise, in the time series and the summary.
TEST_F(CliRunOutputSelection, ContactTemperatureIsTheRailTemperaturePlusTheRise) {
  const fs::path file = scenario("warm.toml",
                                 "[train]\n"
                                 "preset = \"class158-tare\"\n"
                                 "[environment]\n"
                                 "rail_temperature = \"20 °C\"\n"
                                 "brake_demand = { demand = \"emergency\" }\n"
                                 "[[environment.adhesion]]\n"
                                 "condition = \"wet\"\n"
                                 "mu0 = 0.05\n"
                                 "[simulation]\n"
                                 "outputs = [\"contact_temperature\", \"temperature_rise\"]\n");
  const fs::path out = work() / "warm";
  const CommandResult r = labrador("run -q " + quoted(file.string()) + " -o " + quoted(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  constexpr double rail = 293.15;  // 20 °C

  const Csv csv = read_csv(out / "timeseries.csv");
  const std::size_t absolute = csv.column("ws1.contact_temperature [K]");
  const std::size_t rise = csv.column("ws1.temperature_rise [K]");
  double max_rise = 0.0;
  for (const std::vector<double>& row : csv.rows) {
    EXPECT_NEAR(row[absolute] - row[rise], rail, 1e-9);
    max_rise = std::max(max_rise, row[rise]);
  }
  EXPECT_GT(max_rise, 1.0) << "the wheels slide on μ0 = 0.05: the contact heats";

  const nlohmann::json s = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_DOUBLE_EQ(s.at("rail_temperature_K").get<double>(), rail);
  EXPECT_DOUBLE_EQ(s.at("max_contact_temperature_K").get<double>(),
                   rail + s.at("max_temperature_rise_K").get<double>());
  EXPECT_GE(s.at("max_temperature_rise_K").get<double>(), max_rise);
  for (const nlohmann::json& w : s.at("wheelsets")) {
    EXPECT_DOUBLE_EQ(w.at("max_contact_temperature_K").get<double>(),
                     rail + w.at("max_temperature_rise_K").get<double>());
  }
  EXPECT_FALSE(s.contains("max_temperature_K")) << "the old, ambiguous name is gone";
}

}  // namespace
}  // namespace labrador::cli_test
