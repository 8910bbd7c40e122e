// fuzz/scenario_loader_fuzz.cpp — libFuzzer target for the scenario loader.
//
// Feeds arbitrary bytes to load_scenario_text (TOML) and load_scenario_json,
// the paths every scenario file takes (syntax, document tree, field list,
// units, bounds, compile with its resource limits). A scenario is either
// loaded or refused with InputError (exit 2 in the CLI); any other exception,
// a crash, a sanitizer report, a hang or an allocation beyond libFuzzer's
// -rss_limit_mb is a finding. A loaded scenario must also survive its
// resolved echo: the echo is read back and must give the same echo again
// ("reproduces the run bit for bit", README).
// Build and run: scripts/fuzz.sh [seconds].
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

#include "io/input_error.hpp"
#include "io/scenario_loader.hpp"

namespace {

using labrador::io::LoadedScenario;

template <class Load>
std::optional<LoadedScenario> load_or_refuse(Load load) {
  try {
    return load();
  } catch (const labrador::io::InputError&) {
    return std::nullopt;  // refused: the expected outcome for almost every input
  }
}

// Accepted: its echo must be accepted too and be a fixed point. (The echo
// names its source in a comment: the same source, the same echo.)
void check_echo(const LoadedScenario& loaded) {
  const std::string echo = labrador::io::resolved_scenario_toml(loaded.scenario, loaded.source);
  const LoadedScenario again = labrador::io::load_scenario_text(echo, loaded.source);
  if (labrador::io::resolved_scenario_toml(again.scenario, again.source) != echo) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (const auto toml = load_or_refuse([&] { return labrador::io::load_scenario_text(text, "fuzz.toml"); })) {
    check_echo(*toml);
  }
  if (const auto json = load_or_refuse([&] { return labrador::io::load_scenario_json(text, "fuzz.json"); })) {
    check_echo(*json);
  }
  return 0;
}
