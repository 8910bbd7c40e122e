// labrador has no MPI (its initialisation and transport plugins would slow
// every command's start-up): started by mpirun or srun, it hands over to
// labrador-mpi beside it, built with LABRADOR_MPI, so `mpirun -n N labrador
// study …` works and start-up of every other use pays one getenv
// (docs/studies.md, "MPI").
#ifndef LABRADOR_WITH_MPI
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "commands.hpp"
#include "common.hpp"

namespace labrador::cli {

void exec_mpi_build_under_mpi_launcher(char** argv) {
  if (std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr && std::getenv("PMI_SIZE") == nullptr &&
      std::getenv("PMIX_RANK") == nullptr) {
    return;
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path mpi_build = fs::read_symlink("/proc/self/exe", ec).parent_path() / "labrador-mpi";
  if (!ec && fs::exists(mpi_build)) ::execv(mpi_build.c_str(), argv);
  std::cerr << "labrador: started by an MPI launcher, but " << mpi_build
            << " (built with -DLABRADOR_MPI=ON) is not there\n";
  std::exit(bad_input);  // each rank alone would write the same results
}

}  // namespace labrador::cli
#endif
