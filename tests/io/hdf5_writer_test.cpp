// tests/io/hdf5_writer_test.cpp — timeseries.h5 read back with the HDF5 C
// API: every dataset equals the recorded series bit for bit, in recording
// order, with its unit and meaning; the summary and resolved scenario are the
// texts given; and the same run writes the same bytes.
#include "io/hdf5_writer.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/scenario_loader.hpp"
#include "simulation/run.hpp"
#include "simulation/signals.hpp"

namespace labrador::io {
namespace {

namespace fs = std::filesystem;

// A scalar variable-length string: attribute `name` of `object`, or dataset `name` under it.
std::string read_string(hid_t object, const char* name, bool attribute) {
  const hid_t h = attribute ? H5Aopen(object, name, H5P_DEFAULT) : H5Dopen2(object, name, H5P_DEFAULT);
  EXPECT_GE(h, 0) << name;
  const hid_t type = attribute ? H5Aget_type(h) : H5Dget_type(h);
  EXPECT_TRUE(H5Tis_variable_str(type) > 0) << name;
  EXPECT_EQ(H5Tget_cset(type), H5T_CSET_UTF8) << name;
  char* text = nullptr;
  EXPECT_GE(attribute ? H5Aread(h, type, &text) : H5Dread(h, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text), 0) << name;
  std::string s = text ? text : "";
  H5free_memory(text);
  H5Tclose(type);
  attribute ? H5Aclose(h) : H5Dclose(h);
  return s;
}

// Names of the members of `group` in creation order.
std::vector<std::string> members(hid_t group) {
  std::vector<std::string> names;
  const auto add = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  EXPECT_GE(H5Literate(group, H5_INDEX_CRT_ORDER, H5_ITER_INC, nullptr, add, &names), 0);
  return names;
}

class Hdf5Writer : public ::testing::Test {
 protected:
  void SetUp() override {
    const LoadedScenario s = load_default_scenario();
    result_ = run(s.model);
    ASSERT_TRUE(result_.recording);
    path_ = temp_file("first");
    write_timeseries_hdf5(*result_.recording, summary_, scenario_, path_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove(path_, ec);
    fs::remove(temp_file("again"), ec);
  }

  static fs::path temp_file(const std::string& name) {
    return fs::temp_directory_path() / ("labrador-hdf5-test-" + std::to_string(::getpid()) + "-" + name + ".h5");
  }

  RunResult result_;
  fs::path path_;
  const std::string summary_ = "{\"stopping_distance_m\": 1234.5, \"note\": \"μ0 = 0.05\"}\n";
  const std::string scenario_ = "name = \"resolved\"\n[simulation]\nformat = \"hdf5\"\n";
};

TEST_F(Hdf5Writer, EveryDatasetIsTheRecordedSeriesBitForBit) {
  const Recorder& rec = *result_.recording;
  const hid_t file = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0) << path_;
  const hid_t group = H5Gopen2(file, "timeseries", H5P_DEFAULT);
  ASSERT_GE(group, 0);

  std::vector<std::string> expected{"time"};
  for (const Column& c : rec.columns()) expected.push_back(c.name);
  ASSERT_EQ(members(group), expected);

  for (std::size_t k = 0; k < expected.size(); ++k) {
    const hid_t d = H5Dopen2(group, expected[k].c_str(), H5P_DEFAULT);
    ASSERT_GE(d, 0) << expected[k];
    const hid_t type = H5Dget_type(d);
    EXPECT_EQ(H5Tget_class(type), H5T_FLOAT) << expected[k];
    EXPECT_EQ(H5Tget_size(type), sizeof(double)) << expected[k];
    const hid_t space = H5Dget_space(d);
    hsize_t dims[2] = {0, 0};
    ASSERT_EQ(H5Sget_simple_extent_ndims(space), 1) << expected[k];
    H5Sget_simple_extent_dims(space, dims, nullptr);
    ASSERT_EQ(dims[0], rec.rows()) << expected[k];

    std::vector<double> values(rec.rows());
    ASSERT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0) << expected[k];
    for (std::size_t r = 0; r < rec.rows(); ++r) {
      const double recorded = rec.row(r)[k];
      ASSERT_EQ(std::memcmp(&values[r], &recorded, sizeof recorded), 0) << expected[k] << " row " << r;
    }
    const Signal* s = k == 0 ? nullptr : rec.columns()[k - 1].signal;
    EXPECT_EQ(read_string(d, "unit", true), s ? std::string(s->unit) : "s") << expected[k];
    EXPECT_EQ(read_string(d, "meaning", true), s ? std::string(s->meaning) : "Time of the sample") << expected[k];
    H5Sclose(space);
    H5Tclose(type);
    H5Dclose(d);
  }
  H5Gclose(group);
  EXPECT_EQ(read_string(file, "summary", false), summary_);
  EXPECT_EQ(read_string(file, "scenario", false), scenario_);
  H5Fclose(file);
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(Hdf5Writer, TheSameRunWritesTheSameBytes) {
  write_timeseries_hdf5(*result_.recording, summary_, scenario_, temp_file("again"));
  EXPECT_TRUE(bytes(path_) == bytes(temp_file("again"))) << "no modification times or uninitialised bytes in the file";
}

}  // namespace
}  // namespace labrador::io
