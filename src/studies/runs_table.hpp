// studies/runs_table.hpp — runs.csv, written as a study's runs finish.
//
// A study keeps only a few numbers of each run in memory (StudyResults,
// studies/study_run.hpp); its rows go to an anonymous temporary file (the
// spool, gone with the process however it ends) as the runs finish, and the
// output directory's runs.csv is copied from it. Rows are written in run
// order whatever order the runs finish in — on any number of threads or MPI
// ranks — so the file is the same for all: a row that finishes before the
// runs ahead of it waits in memory until they are written (on a pool that
// hands out runs in order, a few rows per worker). A resumed study's rows
// come from the interrupted study's runs.csv, copied as they were when their
// turn comes, so the file equals an uninterrupted study's.
#pragma once

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace labrador::studies {

class RunsTable {
 public:
  // A table of `runs` rows under `header` (without its line break).
  RunsTable(std::string header, std::size_t runs);

  // The runs whose rows `file` (a runs.csv) holds, in run order, one line
  // each after its header: copied from it when their turn comes. Before any add().
  void resume_from(std::filesystem::path file, std::vector<unsigned char> from_file);

  // Run `run`'s row (without its line break), once it has finished.
  // Thread-safe.
  void add(std::size_t run, std::string row);

  // The header and every row so far, in run order: the finished runs'
  // rows, the unfinished left out. Thread-safe; the table is unchanged.
  void read_lines(const std::function<void(std::string_view line)>& line) const;

  [[nodiscard]] const std::string& header() const noexcept { return header_; }

 private:
  void write_ready();  // the rows whose turn has come, to the spool

  mutable std::mutex mutex_;
  std::string header_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> spool_;
  std::size_t next_ = 0;                      // rows before it are in the spool
  std::map<std::size_t, std::string> early_;  // rows finished before their turn
  std::vector<unsigned char> from_file_;      // per run: its row is the resumed file's
  std::filesystem::path file_;
  std::streamoff file_at_ = 0;  // the resumed file's next row
};

}  // namespace labrador::studies
