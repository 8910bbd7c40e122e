// `labrador params`: the parameter reference, generated from the field lists.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "common.hpp"
#include "io/param_reference.hpp"

namespace labrador::cli {

Command add_params_command(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* params = app.add_subcommand("params", "List every parameter with unit, default, meaning and source");
  params->add_flag("--json", *json, "As JSON");
  return {params, [json] {
            std::cout << (*json ? io::parameter_reference_json() : io::parameter_reference_text());
            return ok;
          }};
}

}  // namespace labrador::cli
