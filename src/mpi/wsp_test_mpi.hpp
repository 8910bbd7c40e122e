// mpi/wsp_test_mpi.hpp — the WSP test programme's runs spread over MPI ranks
// (`mpirun -n N labrador wsp-test`, docs/wsp.md §4).
//
// As a study's (mpi/study_mpi.hpp): rank 0 hands out run indices one at a
// time to the ranks that ask and gathers each run's outcome; the other ranks
// run one at a time and write nothing. A run is a function of its index
// (studies/wsp_test_programme.hpp) and an outcome travels as the doubles of
// studies::pack_outcome, so the results are bit-identical to one process.
#pragma once

#include <vector>

#include "studies/wsp_test_programme.hpp"

namespace labrador::mpi {

// On rank 0 (with size() > 1): every run of `plan` on the other ranks, in
// index order. Every run's scenario is compiled here first, so that a bad edit
// fails before any run; a rank's input error is rethrown (io::InputError)
// after every rank has stopped.
std::vector<studies::WspTestOutcome> run_wsp_test(const studies::WspTestPlan& plan, const studies::WspTestLoader& load);

// On the other ranks: runs what rank 0 hands out until it says stop.
void serve_wsp_test(const studies::WspTestPlan& plan, const studies::WspTestLoader& load);

}  // namespace labrador::mpi
