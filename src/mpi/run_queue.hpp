// mpi/run_queue.hpp — the hand-out of runs over MPI ranks that studies and
// the WSP test programme share (mpi/study_mpi.hpp, mpi/wsp_test_mpi.hpp).
//
// Rank 0 hands out run indices one at a time to the ranks that ask and takes
// back each run's doubles; the other ranks run what they are given until
// told to stop. A worker's io::InputError travels as its text and is rethrown
// on rank 0 once every rank has stopped.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace labrador::mpi {

// On rank 0: hands out `todo` and gives each finished run to `take(index,
// doubles)`. Hands out no more once `keep_going()` is false or a worker
// reports its run stopped (a signal); returns when every worker has stopped.
void hand_out_runs(std::span<const unsigned long long> todo,
                   const std::function<void(std::size_t, std::span<const double>)>& take,
                   const std::function<bool()>& keep_going);

// On the other ranks: `run(index)` gives the run's doubles, or nothing when
// the run was stopped by a signal.
void serve_runs(const std::function<std::optional<std::vector<double>>(std::size_t)>& run);

}  // namespace labrador::mpi
