// tests/io/csv_writer_test.cpp — timeseries.csv reads back to the recorded
// doubles bit for bit, in the shortest text that does (exactly std::to_chars'
// text), under a header of plain ASCII names and units.
#include "io/csv_writer.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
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

// The writer's own shortest formatting, on values a stop does not record:
// every magnitude and sign, integers above 2^53, subnormals, the extremes.
TEST(CsvValues, AreStdToCharsTextForEveryKindOfDouble) {
  std::vector<double> values{-0.0,
                             1e-7,
                             123456789012345680.0,
                             9007199254740993.0,
                             1e22,
                             1e23,
                             -1e100,
                             5e-324,
                             std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::max(),
                             -std::numeric_limits<double>::max(),
                             0.1,
                             1.5,
                             100000.0,
                             123456.0,
                             1e15,
                             1e16,
                             1e17};
  std::uint64_t bits = 0x9E3779B97F4A7C15;  // a fixed pseudo-random sequence of bit patterns
  for (int i = 0; i < 200000; ++i) {
    bits = bits * 6364136223846793005ULL + 1442695040888963407ULL;
    const double x = std::bit_cast<double>(bits);
    if (std::isfinite(x)) values.push_back(x);
  }
  for (int k = -2000; k <= 2000; ++k) {
    for (const double scale : {1e-9, 1e-3, 0.01, 1.0, 1e3, 1e9, 1e15, 1e18, 1e21}) values.push_back(scale * k / 7.0);
  }
  values.push_back(std::numeric_limits<double>::infinity());
  values.push_back(std::numeric_limits<double>::quiet_NaN());
  for (const double x : values) {
    char want[64];
    char got[64];
    ASSERT_EQ(std::string(got, write_csv_value(got, x)),
              std::string(want, std::to_chars(want, want + sizeof want, x).ptr))
        << std::bit_cast<std::uint64_t>(x);
  }
}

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
      char text[64];
      ASSERT_EQ(cell, std::string(text, std::to_chars(text, text + sizeof text, row[c]).ptr)) << "row " << r;
    }
  }
}

}  // namespace
}  // namespace labrador::io
