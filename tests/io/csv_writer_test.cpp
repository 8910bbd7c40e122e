// tests/io/csv_writer_test.cpp — timeseries.csv reads back to the recorded
// doubles bit for bit, in the shortest text that does, under a header of
// plain ASCII names and units.
#include "io/csv_writer.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"
#include "simulation/signals.hpp"

namespace labrador::io {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

// The shortest "%.Ng" text that reads back to x: an upper bound on the
// length of the shortest round-trip text, found without std::to_chars.
std::string shortest_printf(double x) {
  char text[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  return text;
}

class CsvWriter : public ::testing::Test {
 protected:
  void SetUp() override {
    const LoadedScenario s = load_default_scenario();
    result_ = run(s.model);
    ASSERT_TRUE(result_.recording);
    std::ostringstream out;
    write_timeseries_csv(*result_.recording, out);
    std::istringstream in(out.str());
    for (std::string line; std::getline(in, line);) lines_.push_back(line);
    ASSERT_EQ(lines_.size(), result_.recording->rows() + 1);
  }
  RunResult result_;
  std::vector<std::string> lines_;
};

TEST_F(CsvWriter, HeaderNamesEveryColumnWithAnAsciiUnit) {
  const Recorder& rec = *result_.recording;
  std::vector<std::string> expected{"time [s]"};
  for (const Column& c : rec.columns()) expected.push_back(c.name + " [" + std::string(c.signal->unit) + "]");
  EXPECT_EQ(split(lines_.front()), expected);
  for (const char c : lines_.front()) ASSERT_LT(static_cast<unsigned char>(c), 0x80) << lines_.front();
  EXPECT_NE(lines_.front().find(",acceleration [m/s^2],"), std::string::npos);
  EXPECT_NE(lines_.front().find(",ws1.friction_brake_torque [N*m],"), std::string::npos);
}

TEST_F(CsvWriter, EveryValueReadsBackBitForBitInItsShortestText) {
  const Recorder& rec = *result_.recording;
  for (std::size_t r = 0; r < rec.rows(); ++r) {
    const std::vector<std::string> cells = split(lines_[r + 1]);
    const std::span<const double> row = rec.row(r);
    ASSERT_EQ(cells.size(), row.size()) << "row " << r;
    for (std::size_t c = 0; c < row.size(); ++c) {
      double x = 0.0;
      const std::string& cell = cells[c];
      const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
      ASSERT_TRUE(error == std::errc() && end == cell.data() + cell.size()) << "row " << r << ": \"" << cell << "\"";
      ASSERT_EQ(std::memcmp(&x, &row[c], sizeof x), 0) << "row " << r << " column " << c << ": " << cell;
      ASSERT_LE(cell.size(), shortest_printf(row[c]).size()) << "row " << r << " column " << c << ": " << cell;
    }
  }
}

}  // namespace
}  // namespace labrador::io
