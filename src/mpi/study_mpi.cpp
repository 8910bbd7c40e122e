#include "mpi/study_mpi.hpp"

#include <mpi.h>

#include <optional>
#include <vector>

#include "mpi/run_queue.hpp"

namespace labrador::mpi {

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

// A run travels as its end reason and its values.
void run_study(studies::StudyResults& r, const std::function<void(std::size_t)>& done, std::stop_token stop_signal) {
  std::vector<unsigned long long> todo;
  for (std::size_t i = 0; i < r.finished.size(); ++i) {
    if (!r.finished[i]) todo.push_back(i);
  }
  std::size_t finished = r.finished_count();
  hand_out_runs(
      todo,
      [&](std::size_t i, std::span<const double> run) {
        studies::record_run(r, i, {static_cast<EndReason>(static_cast<int>(run[0])), {run.begin() + 1, run.end()}});
        if (done) done(++finished);
      },
      [&] { return !stop_signal.stop_requested(); });
}

void serve_study(const studies::StudySpec& spec, const studies::BaseScenario& base, std::stop_token stop_signal) {
  const studies::StudyResults plan = studies::unfinished_results(spec, false);
  serve_runs([&](std::size_t i) -> std::optional<std::vector<double>> {
    const studies::StudyRow result = studies::run_of_study(spec, base, plan.inputs_of(i), i, stop_signal);
    if (result.end == EndReason::cancelled) return std::nullopt;
    std::vector<double> run = {static_cast<double>(static_cast<int>(result.end))};
    run.insert(run.end(), result.values.begin(), result.values.end());
    return run;
  });
}

}  // namespace labrador::mpi
