// plugin_host/wsp_plugin_host.hpp — loading WSP plug-ins (labrador/wsp_controller.h) and
// guarding their calls, for the programs that are dynamically linked.
//
// The static `labrador` cannot dlopen; labrador-study (and labrador-mpi) link
// this and install it, and `labrador` hands a plug-in scenario's command over
// to labrador-study (apps/labrador/main.cpp). The Python module installs the
// loader alone (python/src/module.cpp): there a failed call raises.
//
// The loader refuses, naming the file and what was expected: a file that
// does not exist, one dlopen cannot load (not a shared library, or one for
// another machine), one without the entry symbol, a table of another ABI
// version, a table without one of its functions. A library is loaded once
// per file (by its canonical path) and unloaded when no Model uses it.
//
// The guard (install_wsp_plugin_guard): a call that fails (wsp_plugin.hpp),
// crashes (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT on the calling thread) or
// does not return within its budget (a watchdog thread looks every 10 ms at
// each thread's call; it and the signal handlers start with the first
// plug-in loaded, so a program that loads none is as before) prints a message
// naming the plug-in, the channel and the time, and ends the process with
// `exit_code` before any output is written — output directories are swapped
// into place whole (io/output_directory.hpp), so none is left half-written.
// A crash outside a plug-in call keeps its default action.
#pragma once

#include <memory>

#include "wheelset/wsp_plugin.hpp"

namespace labrador::plugin_host {

// The loader (for set_wsp_plugin_loader). Throws std::runtime_error.
std::shared_ptr<const WspPlugin> load_wsp_plugin_library(const WspPluginRequest& request);

// Installs the loader and the guard: a fault ends the process with `exit_code`.
void install_wsp_plugin_guard(int exit_code);

}  // namespace labrador::plugin_host
