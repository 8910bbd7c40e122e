// io/hdf5_writer.hpp — timeseries.h5: the recorded time series as HDF5, with
// the run's summary and resolved scenario in the same file.
//
// Layout (readable by h5py/pandas and MATLAB's h5read; README shows both):
//   /timeseries/time          double[rows]  attributes unit = "s", meaning
//   /timeseries/<signal>      double[rows]  a train signal ("speed"),
//                                           attributes unit (plain ASCII) and
//                                           meaning
//   /timeseries/<place>.<signal>
//                             double[rows][places]  a vehicle or wheelset
//                                           signal ("ws.creepage") at each
//                                           recorded place, attributes unit,
//                                           meaning and columns (string[places]:
//                                           "ws1.creepage", …, the CSV's names)
//   /summary                  string        summary.json's text
//   /scenario                 string        scenario.resolved.toml's text
// Datasets are in recording order (creation order is tracked). A dataset per
// signal, not per column: creating an HDF5 object costs about 40 µs, and a
// 4-car stop records time and 354 columns in 31 datasets (README "Writing the time
// series"). Strings are variable-length UTF-8. Datasets are contiguous and
// uncompressed: written once, read whole, so chunking would only add cost.
// HDF5 seeks and rewrites its metadata, so the writer is given a path (in the
// output directory's temporary sibling, io/results), not a stream: the data
// then goes straight from a gathering buffer to the file, with no image
// of the whole file in memory.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "simulation/recorder.hpp"

namespace labrador::io {

// `summary_json` and `scenario_toml` are stored as given. `path` must not
// exist (a file or link there is refused, never overwritten). Throws
// std::runtime_error saying why when HDF5 fails — "No space left on device
// (HDF5 could not write a dataset)", for the caller to put after the file's
// name — and leaves no HDF5 state behind; the caller removes the file.
void write_timeseries_hdf5(const Recorder& rec, std::string_view summary_json, std::string_view scenario_toml,
                           const std::filesystem::path& path);

// A column of a table (a study's runs.h5): numbers, or text when `text`.
// Given to Hdf5Table::write, it holds a block's values.
struct Hdf5Column {
  std::string name;
  std::string unit;  // attribute "unit"; "1" for a pure number, empty for text
  bool text = false;
  std::vector<double> numbers;
  std::vector<std::string> texts;
};

// A table: /<group>/<column> one dataset each of `rows` values, in order,
// with its unit attribute, written a block of rows at a time, so that a
// table larger than memory can be; finish() adds /<name>, a text dataset
// for each of `texts` (name, text). `path` and failures as for
// write_timeseries_hdf5. Holds HDF5 (one file at a time) while it lives.
class Hdf5Table {
 public:
  Hdf5Table(const std::filesystem::path& path, std::string_view group, const std::vector<Hdf5Column>& columns,
            std::size_t rows);
  ~Hdf5Table();
  Hdf5Table(const Hdf5Table&) = delete;
  Hdf5Table& operator=(const Hdf5Table&) = delete;

  // The next rows: as many values in each of `block` (the constructor's columns).
  void write(const std::vector<Hdf5Column>& block);
  // Once every row is written.
  void finish(const std::vector<std::pair<std::string, std::string>>& texts);

 private:
  struct Open;
  std::unique_ptr<Open> open_;
};

}  // namespace labrador::io
