#include "mpi/run_queue.hpp"

#include <mpi.h>

#include <string>

#include "io/input_error.hpp"
#include "mpi/study_mpi.hpp"

namespace labrador::mpi {
namespace {

// Worker → rank 0: ready for a first run, a finished run, an input error, or
// its run stopped by a signal. Rank 0 → worker: a run index, or stop.
enum Tag : int { ready = 1, result = 2, failure = 3, work = 4, stop = 5, stopped = 6 };

}  // namespace

void hand_out_runs(std::span<const unsigned long long> todo,
                   const std::function<void(std::size_t, std::span<const double>)>& take,
                   const std::function<bool()>& keep_going) {
  std::size_t next = 0;
  std::string failed;  // the first worker's error, if any, and its rank
  int failed_rank = 0;
  bool stopping = false;  // a rank was stopped by a signal
  for (int active = size() - 1; active > 0;) {
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == result) {
      int count = 0;
      MPI_Get_count(&status, MPI_DOUBLE, &count);
      std::vector<double> buf(static_cast<std::size_t>(count));
      MPI_Recv(buf.data(), count, MPI_DOUBLE, status.MPI_SOURCE, result, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      take(static_cast<std::size_t>(buf[0]), std::span<const double>(buf).subspan(1));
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
    if (failed.empty() && !stopping && keep_going() && next < todo.size()) {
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

void serve_runs(const std::function<std::optional<std::vector<double>>(std::size_t)>& run) {
  MPI_Send(nullptr, 0, MPI_CHAR, 0, ready, MPI_COMM_WORLD);
  for (;;) {
    unsigned long long i = 0;
    MPI_Status status;
    MPI_Recv(&i, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == stop) return;
    try {
      const std::optional<std::vector<double>> values = run(static_cast<std::size_t>(i));
      if (!values) {
        MPI_Send(nullptr, 0, MPI_CHAR, 0, stopped, MPI_COMM_WORLD);
        continue;
      }
      std::vector<double> buf = {static_cast<double>(i)};
      buf.insert(buf.end(), values->begin(), values->end());
      MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_DOUBLE, 0, result, MPI_COMM_WORLD);
    } catch (const io::InputError& e) {
      const std::string text = e.what();
      MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, failure, MPI_COMM_WORLD);
    }
  }
}

}  // namespace labrador::mpi
