// io/hdf5_writer.hpp — timeseries.h5: the recorded time series as HDF5, with
// the run's summary and resolved scenario in the same file.
//
// Layout (readable by h5py/pandas and MATLAB's h5read; README shows both):
//   /timeseries/time          double[rows]  attributes unit = "s", meaning
//   /timeseries/<column>      double[rows]  one per recorded column ("speed",
//                                           "ws3.creepage"), attributes unit
//                                           (plain ASCII) and meaning; in
//                                           recording order (creation order
//                                           is tracked)
//   /summary                  string        summary.json's text
//   /scenario                 string        scenario.resolved.toml's text
// Strings are variable-length UTF-8. Datasets are contiguous and
// uncompressed: written once, read whole, so chunking would only add cost.
// The file is built in memory (HDF5's core driver) and handed to `out`, so
// it goes through the same atomic output directory as every other file.
#pragma once

#include <ostream>
#include <string_view>

#include "simulation/recorder.hpp"

namespace labrador::io {

// `summary_json` and `scenario_toml` are stored as given. Throws
// std::runtime_error if HDF5 fails.
void write_timeseries_hdf5(const Recorder& rec, std::string_view summary_json, std::string_view scenario_toml,
                           std::ostream& out);

}  // namespace labrador::io
