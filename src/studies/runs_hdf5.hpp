// studies/runs_hdf5.hpp — runs.h5: a study's table as HDF5, beside runs.csv.
//
// Layout (read back by tests/cli/read_runs_hdf5.py with h5py and pandas):
//   /runs/run            double[N]  run number from 1
//   /runs/<varied key>   string[N]  the value as runs.csv writes it ("60 mph")
//   /runs/end            string[N]  end reason
//   /runs/<measure>      double[N]  attribute unit (SI, ASCII; "1" a ratio,
//                                   absent for counts and flags); NaN where a
//                                   run lacks the value
//   /study               string     study.resolved.toml's text
// Columns are in runs.csv's order (creation order is tracked), so
// `pd.DataFrame({k: f["runs"][k][()] for k in f["runs"]})` is runs.csv.
#pragma once

#include <filesystem>
#include <string>

#include "studies/study_run.hpp"

namespace labrador::studies {

// Needs every run finished; reads the rows back from runs.csv (r.table) a
// block at a time. Throws std::runtime_error if HDF5 fails.
void write_runs_hdf5(const StudySpec& spec, const StudyResults& r, const std::string& resolved_toml,
                     const std::filesystem::path& path);

}  // namespace labrador::studies
