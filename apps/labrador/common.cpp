#include "common.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "io/input_error.hpp"
#include "io/results.hpp"
#include "io/scenario_library.hpp"

namespace labrador::cli {
namespace {

namespace fs = std::filesystem;

// A valid scenario cannot make a run go non-finite, so the tests of that path
// (exit 3, nothing written) set LABRADOR_TEST_NON_FINITE=1: the compiled model
// is corrupted as tests/simulation/non_finite_test.cpp does.
void inject_test_fault(io::LoadedScenario& loaded) {
  const char* fault = std::getenv("LABRADOR_TEST_NON_FINITE");
  if (fault != nullptr && std::string_view(fault) == "1" && !loaded.model.wheelsets.empty()) {
    loaded.model.wheelsets.front().wheel.radius = std::numeric_limits<double>::quiet_NaN();
    loaded.model.wheelset_batches = wheelset_batches(loaded.model);
  }
}

io::LoadedScenario load_named(const std::string& name, const std::vector<io::Assignment>& edits) {
  if (fs::exists(name)) return io::load_scenario_file(name, edits);
  const io::LibraryEntry* entry = io::find_library_entry(name);
  if (entry != nullptr && entry->kind == io::LibraryKind::study) {
    bad_name(name, "this is a study, not a scenario", "labrador study " + name);
  }
  if (entry != nullptr && entry->kind != io::LibraryKind::preset) {
    return io::load_scenario_text(entry->text, "scenarios/" + std::string(entry->path) + std::string(builtin), edits);
  }
  if (entry != nullptr) {
    bad_name(name, "this is a train preset, not a scenario",
             "a scenario that uses it: [train] preset = \"" + name + "\"");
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
  inject_test_fault(loaded);
  return loaded;
}

void print_warnings(const io::LoadedScenario& loaded) {
  for (const io::InputProblem& w : loaded.warnings) std::cerr << w.message() << "\n";
}

void hand_over(const char* name, char** argv) {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const std::string program = (self.parent_path() / name).string();
  ::execv(program.c_str(), argv);
  throw io::OutputError(
      fmt::format("{} needs the program {} beside {}: {}", argv[0], name, self.string(), std::strerror(errno)));
}

}  // namespace labrador::cli
