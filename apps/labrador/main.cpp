// labrador — command line. No physics here: it loads, runs and writes
// through the library, and maps failures to documented exit codes. Each
// command is its own file (commands.hpp); this one parses and dispatches.
//
// Exit codes: 0 success; 1 internal error; 2 bad input (scenario file,
// command line, output directory); 3 the run failed (non-finite state);
// 4 a validation case failed; 128 + the signal's number when stopped by
// Ctrl-C (130), SIGTERM (143) or SIGHUP (129): a run writes nothing, a study
// keeps the runs finished so far (--resume continues it; stop_signals.hpp).
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "io/input_error.hpp"
#include "io/results.hpp"
#include "studies/batch.hpp"
#include "stop_signals.hpp"
#include "wheelset/wsp_plugin.hpp"
#ifdef LABRADOR_WITH_MPI
#include "mpi/study_mpi.hpp"
#endif
#ifdef LABRADOR_WITH_PLUGINS
#include "plugin_host/wsp_plugin_host.hpp"
#endif

namespace {

// The project version, with `git describe` of the checkout it was configured from.
std::string version_text() {
  std::string text = "labrador " LABRADOR_VERSION;
  if (!std::string_view(LABRADOR_GIT_DESCRIBE).empty()) text += " (git " LABRADOR_GIT_DESCRIBE ")";
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace labrador;
  using namespace labrador::cli;
#ifdef LABRADOR_WITH_MPI
  // mpirun passes SIGTERM to every rank: the others must live on, to
  // MPI_Finalize, until rank 0 has written the runs finished.
  std::optional<StopSignals> worker_signals;
  const mpi::Session session(argc, argv);
  if (mpi::rank() != 0) worker_signals.emplace();
#else
  exec_mpi_build_under_mpi_launcher(argv);
#endif
  studies::keep_freed_memory();
#ifdef LABRADOR_WITH_PLUGINS
  // A WSP plug-in's failed call, crash or hang ends the run with exit 3 (docs/wsp.md).
  plugin_host::install_wsp_plugin_guard(run_failed);
#endif
  CLI::App app{"labrador — passenger-train braking under low wheel–rail adhesion (LABRADOR model)"};
  app.set_version_flag("--version", version_text());
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success, 1 internal error, 2 bad input (scenario, command line, output directory), "
      "3 run failed (non-finite state), 4 a validation case failed, 128 + signal when stopped: 130 Ctrl-C, 143 "
      "SIGTERM, 129 SIGHUP (a run writes nothing, a study keeps the runs finished).");

  // In the order `labrador --help` lists them.
  const Command commands[] = {
      add_run_command(app),      add_check_command(app), add_validate_command(app), add_study_command(app, argv),
      add_list_command(app),     add_show_command(app),  add_params_command(app),   add_serve_command(app, argc, argv),
      add_wsp_test_command(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? ok : bad_input;
  }

  try {
    for (const Command& c : commands) {
      if (*c.app) return c.run();
    }
  } catch (const io::InputError& e) {
    std::cerr << e.what() << "\n";
    return bad_input;
  } catch (const io::OutputError& e) {
    std::cerr << "labrador: " << e.what() << "\n";
    return bad_input;
  } catch (const WspPluginHostNeeded& e) {
    // A WSP plug-in scenario: the same command in labrador-study, which can load it.
#ifndef LABRADOR_WITH_PLUGINS
    try {
      hand_over("labrador-study", argv);
    } catch (const io::OutputError& failed) {
      std::cerr << "labrador: " << failed.what() << "\n";
      return bad_input;
    }
#endif
    std::cerr << "labrador: internal error: " << e.what() << "\n";
    return internal_error;
  } catch (const std::exception& e) {
    std::cerr << "labrador: internal error: " << e.what() << "\n";
    return internal_error;
  }
  return internal_error;
}
