// `labrador show`: a built-in scenario, preset or study, as its TOML.
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "io/scenario_library.hpp"

namespace labrador::cli {
namespace {

int show_command(const std::string& name) {
  const io::LibraryEntry* entry = io::find_library_entry(name);
  if (entry == nullptr) {
    bad_name(
        name, "no built-in scenario or preset of that name",
        "one of (labrador list): " + io::runnable_names() + ", or a preset",
        io::closest_library_name(name, {io::LibraryKind::preset, io::LibraryKind::scenario, io::LibraryKind::validation,
                                        io::LibraryKind::benchmark, io::LibraryKind::study}));
  }
  std::cout << entry->text;
  return ok;
}

}  // namespace

Command add_show_command(CLI::App& app) {
  auto name = std::make_shared<std::string>();
  CLI::App* show = app.add_subcommand("show", "Print a built-in scenario or preset (TOML), to start a scenario from");
  show->add_option("name", *name, "Its name, as labrador list gives it")->required();
  return {show, [name] { return show_command(*name); }};
}

}  // namespace labrador::cli
