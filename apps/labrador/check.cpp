// `labrador check`: read and compile a scenario file without running it.
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"

namespace labrador::cli {

Command add_check_command(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  CLI::App* check = app.add_subcommand("check", "Validate a scenario file without running it");
  check->add_option("scenario", *file, "Scenario file (TOML)")->required()->check(CLI::ExistingFile);
  return {check, [file] {
            const io::LoadedScenario loaded = load(*file);
            print_warnings(loaded);
            std::cout << fmt::format("{}: OK — {} vehicle(s), {} wheelsets\n", loaded.source,
                                     loaded.model.vehicles.size(), loaded.model.wheelsets.size());
            return ok;
          }};
}

}  // namespace labrador::cli
