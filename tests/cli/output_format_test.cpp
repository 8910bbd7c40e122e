// tests/cli/output_format_test.cpp — choosing the time series through the real
// command line: simulation.format and --format (the flag wins, and the
// resolved echo says what was written), HDF5 from parallel runs, and signals
// selected by place, in CSV and in HDF5 (a dataset per signal, the places as
// columns).
#include <gtest/gtest.h>
#include <hdf5.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

constexpr std::string_view hdf5_signature = "\x89HDF\r\n\x1a\n";

bool is_hdf5(const fs::path& p) { return read_text(p).starts_with(hdf5_signature); }

std::string first_line(const fs::path& p) {
  std::istringstream in(read_text(p));
  std::string line;
  std::getline(in, line);
  return line;
}

// The value of the resolved echo's `format = …` line, without quotes.
std::string format_line(const fs::path& resolved) {
  const std::vector<std::string> lines = lines_with(read_text(resolved), "format = ");
  if (lines.size() != 1) return "(" + std::to_string(lines.size()) + " format lines)";
  std::string value = lines.front().substr(lines.front().find('=') + 1);
  std::erase_if(value, [](char c) { return c == ' ' || c == '"' || c == '\''; });
  return value;
}

using CliOutputFormat = CliTest;

TEST_F(CliOutputFormat, FormatFlagWritesHdf5AndTheEchoSaysSo) {
  const fs::path out = work() / "h5";
  const CommandResult r = labrador("run -q --format hdf5 -o " + quoted(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(out), (std::set<std::string>{".labrador-manifest", "events.csv", "scenario.resolved.toml",
                                                 "summary.json", "timeseries.h5"}));
  EXPECT_TRUE(is_hdf5(out / "timeseries.h5"));
  EXPECT_EQ(format_line(out / "scenario.resolved.toml"), "hdf5");

  // The echo alone reproduces the format.
  const fs::path again = work() / "again";
  const CommandResult r2 =
      labrador("run -q " + quoted((out / "scenario.resolved.toml").string()) + " -o " + quoted(again.string()));
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_TRUE(is_hdf5(again / "timeseries.h5"));
}

TEST_F(CliOutputFormat, ScenarioChoosesHdf5AndTheFlagOverridesIt) {
  const fs::path file = scenario("h5.toml", "[train]\npreset = \"class153\"\n[simulation]\nformat = \"hdf5\"\n");
  const fs::path from_file = work() / "from-file";
  CommandResult r = labrador("run -q " + quoted(file.string()) + " -o " + quoted(from_file.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(is_hdf5(from_file / "timeseries.h5"));
  EXPECT_FALSE(fs::exists(from_file / "timeseries.csv"));

  const fs::path from_flag = work() / "from-flag";
  r = labrador("run -q --format csv " + quoted(file.string()) + " -o " + quoted(from_flag.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(from_flag / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(from_flag / "timeseries.h5"));
  EXPECT_EQ(format_line(from_flag / "scenario.resolved.toml"), "csv");
}

TEST_F(CliOutputFormat, ParallelRunsEachWriteTheirHdf5) {
  for (const char* name : {"a.toml", "b.toml", "c.toml"}) {
    scenario(name, "[train]\npreset = \"class153\"\n[simulation]\noutputs = [\"speed\", \"ws*.creepage\"]\n");
  }
  const CommandResult r =
      labrador("run -q -j 3 --format hdf5 " + quoted(in().string()) + " -o " + quoted((work() / "all").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"a", "b", "c"}) EXPECT_TRUE(is_hdf5(work() / "all" / name / "timeseries.h5")) << name;
}

TEST_F(CliOutputFormat, UnknownFormatIsBadInputAndRunsNothing) {
  const CommandResult r = labrador("run -q --format xml -o out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--format"), std::string::npos) << r.err;
  EXPECT_TRUE(entries(work()).empty());

  const fs::path file = scenario("bad.toml", "[train]\npreset = \"class153\"\n[simulation]\nformat = \"xml\"\n");
  const CommandResult r2 = labrador("check " + quoted(file.string()));
  EXPECT_EQ(r2.exit_code, 2);
  EXPECT_NE(r2.err.find("simulation.format"), std::string::npos) << r2.err;
  EXPECT_NE(r2.err.find("hdf5"), std::string::npos) << r2.err;
}

TEST_F(CliOutputFormat, SignalsSelectedByPlace) {
  const fs::path file = scenario("places.toml",
                                 "[train]\n"
                                 "preset = \"class158-tare\"\n"
                                 "\n"
                                 "[simulation]\n"
                                 "outputs = [\"ws7-8.locked\", \"veh2.gradient\", \"ws1.creepage\", \"speed\"]\n");
  const fs::path out = work() / "places";
  const CommandResult r = labrador("run -q " + quoted(file.string()) + " -o " + quoted(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(first_line(out / "timeseries.csv"),
            "time [s],speed [m/s],veh2.gradient [1],ws1.creepage [1],ws7.locked [1],ws8.locked [1]");

  // The same selection as HDF5: one dataset per signal, its places named.
  const fs::path h5 = work() / "places-h5";
  const CommandResult r5 = labrador("run -q --format hdf5 " + quoted(file.string()) + " -o " + quoted(h5.string()));
  ASSERT_EQ(r5.exit_code, 0) << r5.err;
  const hid_t f = H5Fopen((h5 / "timeseries.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  std::vector<std::string> names;
  const auto add = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  const hid_t g = H5Gopen2(f, "timeseries", H5P_DEFAULT);
  ASSERT_GE(H5Literate(g, H5_INDEX_CRT_ORDER, H5_ITER_INC, nullptr, add, &names), 0);
  EXPECT_EQ(names, (std::vector<std::string>{"time", "speed", "veh.gradient", "ws.creepage", "ws.locked"}));
  const hid_t d = H5Dopen2(g, "ws.locked", H5P_DEFAULT);
  ASSERT_GE(d, 0);
  const hid_t space = H5Dget_space(d);
  hsize_t dims[2] = {0, 0};
  ASSERT_EQ(H5Sget_simple_extent_ndims(space), 2);
  H5Sget_simple_extent_dims(space, dims, nullptr);
  EXPECT_EQ(dims[1], 2U);
  const hid_t a = H5Aopen(d, "columns", H5P_DEFAULT);
  ASSERT_GE(a, 0);
  const hid_t type = H5Aget_type(a);
  char* columns[2] = {nullptr, nullptr};
  ASSERT_GE(H5Aread(a, type, columns), 0);
  EXPECT_STREQ(columns[0], "ws7.locked");
  EXPECT_STREQ(columns[1], "ws8.locked");
  for (char* c : columns) H5free_memory(c);
  H5Tclose(type);
  H5Aclose(a);
  H5Sclose(space);
  H5Dclose(d);
  H5Gclose(g);
  H5Fclose(f);
}

TEST_F(CliOutputFormat, ParamsDescribesPatternsAndFormat) {
  const CommandResult r = labrador("params");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* text : {"simulation.format", "csv | hdf5", "ws3-6.adhesion", "veh2.*", "PLACE.SIGNAL"}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace labrador::cli_test
