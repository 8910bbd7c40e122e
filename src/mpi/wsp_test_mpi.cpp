#include "mpi/wsp_test_mpi.hpp"

#include <mpi.h>

#include <string>

#include "io/input_error.hpp"
#include "mpi/study_mpi.hpp"

namespace labrador::mpi {
namespace {

// Worker → rank 0: ready for a first run, an outcome, an input error.
// Rank 0 → worker: a run index, or stop.
enum Tag : int { ready = 11, outcome = 12, failure = 13, work = 14, stop = 15 };

}  // namespace

std::vector<studies::WspTestOutcome> run_wsp_test(const studies::WspTestPlan& plan,
                                                  const studies::WspTestLoader& load) {
  for (std::size_t i = 0; i < plan.case_of.size(); ++i) load(studies::wsp_test_run_edits(plan, i));
  std::vector<studies::WspTestOutcome> outcomes(plan.case_of.size());
  unsigned long long next = 0;
  std::string failed;  // the first worker's error, if any, and its rank
  int failed_rank = 0;
  for (int active = size() - 1; active > 0;) {
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == outcome) {
      int count = 0;
      MPI_Get_count(&status, MPI_DOUBLE, &count);
      std::vector<double> buf(static_cast<std::size_t>(count));
      MPI_Recv(buf.data(), count, MPI_DOUBLE, status.MPI_SOURCE, outcome, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      outcomes[static_cast<std::size_t>(buf[0])] = studies::unpack_outcome(std::span<const double>(buf).subspan(1));
    } else {
      int count = 0;
      MPI_Get_count(&status, MPI_CHAR, &count);
      std::string text(static_cast<std::size_t>(count), '\0');
      MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (status.MPI_TAG == failure && failed.empty()) {
        failed = text;
        failed_rank = status.MPI_SOURCE;
      }
    }
    if (failed.empty() && next < outcomes.size()) {
      MPI_Send(&next, 1, MPI_UNSIGNED_LONG_LONG, status.MPI_SOURCE, work, MPI_COMM_WORLD);
      ++next;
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
  return outcomes;
}

void serve_wsp_test(const studies::WspTestPlan& plan, const studies::WspTestLoader& load) {
  MPI_Send(nullptr, 0, MPI_CHAR, 0, ready, MPI_COMM_WORLD);
  for (;;) {
    unsigned long long i = 0;
    MPI_Status status;
    MPI_Recv(&i, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == stop) return;
    try {
      std::vector<double> buf = {static_cast<double>(i)};
      const std::vector<double> packed = studies::pack_outcome(studies::run_wsp_test_one(plan, load, i));
      buf.insert(buf.end(), packed.begin(), packed.end());
      MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_DOUBLE, 0, outcome, MPI_COMM_WORLD);
    } catch (const io::InputError& e) {
      const std::string text = e.what();
      MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, failure, MPI_COMM_WORLD);
    }
  }
}

}  // namespace labrador::mpi
