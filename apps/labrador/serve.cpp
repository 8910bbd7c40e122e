// `labrador serve ARGS`: the server is its own executable, labrador-serve,
// beside this one (apps/serve/): Debian's cpp-httplib is a shared library,
// and loading it (with OpenSSL) would cost every other command its start-up
// time (README "Performance").
#include <algorithm>
#include <string_view>

#include "commands.hpp"
#include "common.hpp"

namespace labrador::cli {
namespace {

[[noreturn]] void serve_command(int argc, char** argv) {
  const int at = static_cast<int>(std::find(argv, argv + argc, std::string_view("serve")) - argv);
  argv[at] = const_cast<char*>("labrador serve");  // its name in messages
  hand_over("labrador-serve", argv + at);
}

}  // namespace

Command add_serve_command(CLI::App& app, int argc, char** argv) {
  // Its options are labrador-serve's, which parses them (`labrador serve --help`).
  CLI::App* serve = app.add_subcommand("serve",
                                       "Start the browser workbench (docs/workbench.md): the page and its "
                                       "JSON API over HTTP, on this machine only unless --host says otherwise");
  serve->prefix_command();
  serve->set_help_flag();
  return {serve, [argc, argv]() -> int { serve_command(argc, argv); }};
}

}  // namespace labrador::cli
