// io/scenario_library.hpp — the built-in scenario library by name, for
// `labrador list`, `labrador run NAME` and `labrador show NAME`.
//
// Names are the file's path under scenarios/ without ".toml", with the
// "presets/" and "library/" folders left out: "class158-tare" (a train
// preset), "default", "class158-leaf-patch" (a library scenario),
// "validation/ideal-stop", "benchmark/stop-1car", "studies/autumn-monte-carlo"
// (a study file, docs/studies.md: `labrador study NAME`, not `run`).
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace labrador::io {

enum class LibraryKind { preset, scenario, validation, benchmark, study };

struct LibraryEntry {
  std::string name;
  LibraryKind kind = LibraryKind::scenario;
  std::string_view path;  // under scenarios/
  std::string_view text;  // the TOML, as shipped
  std::string title;      // its `name`, or else the first sentence of its leading comment
};

// Every file of the library, presets first, each group sorted by name.
std::vector<LibraryEntry> library_entries();

// The entry called `name`, or nullptr.
const LibraryEntry* find_library_entry(std::string_view name);

// The entry once called `name` where that is not its name now: the Python
// package named scenarios by their path without ".toml"
// ("library/class158-leaf-patch"). Accepted, with a pointer to the name,
// for a release; nullptr for any other name.
const LibraryEntry* find_renamed_library_entry(std::string_view name);

// "default, class158-dry-wet-patch, …": the names of the runnable entries, for messages.
std::string runnable_names();

// The name of an entry of one of `kinds` closest to a misspelt `name`
// (core/suggest.hpp), or none when no name is close.
std::optional<std::string> closest_library_name(std::string_view name, std::initializer_list<LibraryKind> kinds);

}  // namespace labrador::io
