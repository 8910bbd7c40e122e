// apps/labrador/commands.hpp — the commands of labrador, one file each
// (run.cpp, check.cpp, …). Each adds its subcommand and options to the
// command line and returns what runs it once the line has parsed; main.cpp
// only parses and dispatches.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace labrador::cli {

struct Command {
  CLI::App* app = nullptr;   // the subcommand: true when the command line chose it
  std::function<int()> run;  // runs it; returns the exit code (common.hpp)
};

Command add_run_command(CLI::App& app);
Command add_check_command(CLI::App& app);
Command add_validate_command(CLI::App& app);
Command add_study_command(CLI::App& app, char** argv);
Command add_list_command(CLI::App& app);
Command add_show_command(CLI::App& app);
Command add_params_command(CLI::App& app);
Command add_serve_command(CLI::App& app, int argc, char** argv);
Command add_wsp_test_command(CLI::App& app);

#ifndef LABRADOR_WITH_MPI
// Started by mpirun or srun, hands over to labrador-mpi (mpi_hand_off.cpp).
void exec_mpi_build_under_mpi_launcher(char** argv);
#endif

}  // namespace labrador::cli
