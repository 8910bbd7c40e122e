#include "common.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <utility>

#include <fmt/format.h>

#include "io/input_error.hpp"
#include "io/results.hpp"
#include "io/scenario_library.hpp"
#ifdef LABRADOR_TEST_NON_FINITE
#include "cli/non_finite_fault.hpp"
#endif

namespace labrador::cli {
namespace {

namespace fs = std::filesystem;

io::LoadedScenario load_named(const std::string& name, const std::vector<io::Assignment>& edits) {
  if (fs::exists(name)) return io::load_scenario_file(name, edits);
  const io::LibraryEntry* entry = io::find_library_entry(name);
  if (entry == nullptr) entry = io::find_renamed_library_entry(name);
  if (entry != nullptr && entry->name != name) {
    std::cerr << "labrador: '" << name << "' is now called '" << entry->name
              << "' (labrador list); the old name will be refused in a later release\n";
  }
  if (entry != nullptr && entry->kind == io::LibraryKind::study) {
    bad_name(name, "this is a study, not a scenario", "labrador study " + entry->name);
  }
  if (entry != nullptr && entry->kind != io::LibraryKind::preset) {
    return io::load_scenario_text(entry->text, "scenarios/" + std::string(entry->path) + std::string(builtin), edits);
  }
  if (entry != nullptr) {
    bad_name(name, "this is a train preset, not a scenario",
             "a scenario that uses it: [train] preset = \"" + entry->name + "\"");
  }
  bad_name(name, "no such file, nor a built-in scenario of that name",
           "a scenario file or one of (labrador list): " + io::runnable_names(),
           io::closest_library_name(
               name, {io::LibraryKind::scenario, io::LibraryKind::validation, io::LibraryKind::benchmark}));
}

}  // namespace

void bad_name(const std::string& name, std::string problem, std::string expected,
              const std::optional<std::string>& near) {
  io::InputProblem p;
  p.file = name;
  p.problem = std::move(problem);
  if (near) p.suggestion = *near;
  p.expected = std::move(expected);
  throw io::InputError({p});
}

io::LoadedScenario load(const std::string& path, const std::vector<io::Assignment>& edits) {
  io::LoadedScenario loaded = path.empty() ? io::load_default_scenario(edits) : load_named(path, edits);
#ifdef LABRADOR_TEST_NON_FINITE
  cli_test::make_non_finite(loaded);  // only in the test build, labrador-test-non-finite
#endif
  return loaded;
}

void print_warnings(const io::LoadedScenario& loaded) {
  for (const io::InputProblem& w : loaded.warnings) std::cerr << w.message() << "\n";
}

CLI::Validator output_directory_name() {
  return {[](const std::string& name) {
            return name.empty() ? std::string("an output directory, not an empty name (leave -o out for the default)")
                                : std::string();
          },
          ""};
}

void hand_over(const char* name, char** argv) {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const std::string program = (self.parent_path() / name).string();
  ::execv(program.c_str(), argv);
  throw io::OutputError(
      fmt::format("{} needs the program {} beside {}: {}", argv[0], name, self.string(), std::strerror(errno)));
}

}  // namespace labrador::cli
