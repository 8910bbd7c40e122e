#include "mpi/study_mpi.hpp"

#include <mpi.h>

#include <string>
#include <vector>

#include "io/input_error.hpp"

namespace labrador::mpi {
namespace {

// Worker → rank 0: ready for a first run, a finished row, an input error, or
// its run stopped by a signal. Rank 0 → worker: a run index, or stop.
enum Tag : int { ready = 1, row = 2, failure = 3, work = 4, stop = 5, stopped = 6 };

}  // namespace

Session::Session(int& argc, char**& argv) { MPI_Init(&argc, &argv); }
Session::~Session() { MPI_Finalize(); }

int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

void run_study(studies::StudyResults& r, const std::function<void(std::size_t)>& done, std::stop_token stop_signal) {
  std::vector<unsigned long long> todo;
  for (std::size_t i = 0; i < r.finished.size(); ++i) {
    if (!r.finished[i]) todo.push_back(i);
  }
  std::size_t next = 0;
  std::size_t finished = r.finished_count();
  std::string failed;  // the first worker's error, if any, and its rank
  int failed_rank = 0;
  bool stopping = false;  // a rank was stopped by a signal
  for (int active = size() - 1; active > 0;) {
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == row) {
      int count = 0;
      MPI_Get_count(&status, MPI_DOUBLE, &count);
      std::vector<double> buf(static_cast<std::size_t>(count));
      MPI_Recv(buf.data(), count, MPI_DOUBLE, status.MPI_SOURCE, row, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      const auto i = static_cast<std::size_t>(buf[0]);
      studies::record_run(r, i, {static_cast<EndReason>(static_cast<int>(buf[1])), {buf.begin() + 2, buf.end()}});
      if (done) done(++finished);
    } else {
      int count = 0;
      MPI_Get_count(&status, MPI_CHAR, &count);
      std::string text(static_cast<std::size_t>(count), '\0');
      MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (status.MPI_TAG == failure && failed.empty()) {
        failed = text;
        failed_rank = status.MPI_SOURCE;
      }
      stopping = stopping || status.MPI_TAG == stopped;
    }
    if (failed.empty() && !stopping && !stop_signal.stop_requested() && next < todo.size()) {
      MPI_Send(&todo[next++], 1, MPI_UNSIGNED_LONG_LONG, status.MPI_SOURCE, work, MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_UNSIGNED_LONG_LONG, status.MPI_SOURCE, stop, MPI_COMM_WORLD);
      --active;
    }
  }
  if (!failed.empty()) {
    io::InputProblem p;
    p.file = "MPI rank " + std::to_string(failed_rank);
    p.problem = failed;
    p.expected = "a valid scenario in every run";
    throw io::InputError({p});
  }
}

void serve_study(const studies::StudySpec& spec, const studies::BaseScenario& base, std::stop_token stop_signal) {
  const studies::StudyResults plan = studies::unfinished_results(spec, false);
  MPI_Send(nullptr, 0, MPI_CHAR, 0, ready, MPI_COMM_WORLD);
  for (;;) {
    unsigned long long i = 0;
    MPI_Status status;
    MPI_Recv(&i, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == stop) return;
    try {
      const studies::StudyRow result = studies::run_of_study(spec, base, plan.inputs_of(i), i, stop_signal);
      if (result.end == EndReason::cancelled) {
        MPI_Send(nullptr, 0, MPI_CHAR, 0, stopped, MPI_COMM_WORLD);
        continue;
      }
      std::vector<double> buf = {static_cast<double>(i), static_cast<double>(static_cast<int>(result.end))};
      buf.insert(buf.end(), result.values.begin(), result.values.end());
      MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_DOUBLE, 0, row, MPI_COMM_WORLD);
    } catch (const io::InputError& e) {
      const std::string text = e.what();
      MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, failure, MPI_COMM_WORLD);
    }
  }
}

}  // namespace labrador::mpi
