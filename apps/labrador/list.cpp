// `labrador list`: the built-in library, by kind, with titles.
#include <algorithm>
#include <iostream>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "io/scenario_library.hpp"

namespace labrador::cli {
namespace {

int list_command() {
  constexpr std::pair<io::LibraryKind, const char*> groups[] = {
      {io::LibraryKind::preset, "Train presets ([train] preset = \"NAME\"; labrador show NAME):"},
      {io::LibraryKind::scenario, "Scenarios (labrador run NAME; labrador show NAME):"},
      {io::LibraryKind::validation, "Validation cases (labrador validate runs them all):"},
      {io::LibraryKind::benchmark, "Benchmark stops (scripts/bench.sh):"},
      {io::LibraryKind::study, "Studies (labrador study NAME; docs/studies.md):"},
  };
  const std::vector<io::LibraryEntry> entries = io::library_entries();
  std::size_t width = 0;
  for (const io::LibraryEntry& e : entries) width = std::max(width, e.name.size());
  for (const auto& [kind, heading] : groups) {
    std::cout << heading << "\n";
    for (const io::LibraryEntry& e : entries) {
      if (e.kind == kind) std::cout << fmt::format("  {:<{}}  {}\n", e.name, width, e.title);
    }
  }
  return ok;
}

}  // namespace

Command add_list_command(CLI::App& app) {
  return {app.add_subcommand("list", "List the built-in train presets and scenarios with their titles"), list_command};
}

}  // namespace labrador::cli
