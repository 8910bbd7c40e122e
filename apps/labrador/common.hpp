// apps/labrador/common.hpp — what several commands of labrador share: exit
// codes, loading a scenario by file or built-in name, and handing over to a
// sibling executable.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/document_edit.hpp"
#include "io/scenario_loader.hpp"

namespace labrador::cli {

enum ExitCode { ok = 0, internal_error = 1, bad_input = 2, run_failed = 3, validation_failed = 4 };

// How a scenario's source ends when it came from the built-in library.
constexpr std::string_view builtin = " (built in)";

// A name that is not what the command takes: bad input, naming what it may be.
// `near`: the library name closest to a misspelt one, if any.
[[noreturn]] void bad_name(const std::string& name, std::string problem, std::string expected,
                           const std::optional<std::string>& near = std::nullopt);

// A scenario file, or else a scenario of the built-in library by name
// (`labrador list`); the built-in default when `path` is empty.
io::LoadedScenario load(const std::string& path, const std::vector<io::Assignment>& edits = {});

// Unusual values, before the run; -q leaves them to summary.json.
void print_warnings(const io::LoadedScenario& loaded);

// The check of -o/--output: an empty name (-o '', a variable unset) would
// quietly mean the default directory.
CLI::Validator output_directory_name();

// Runs the program `name` beside this one with `argv` in place of this
// process; returns only by throwing, when it cannot.
[[noreturn]] void hand_over(const char* name, char** argv);

}  // namespace labrador::cli
