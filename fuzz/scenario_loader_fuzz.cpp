// fuzz/scenario_loader_fuzz.cpp — libFuzzer target for the scenario loader.
//
// Feeds arbitrary bytes to load_scenario_text, the path every scenario file
// takes (TOML syntax, field list, units, bounds, compile with its resource
// limits). A scenario is either loaded or refused with InputError (exit 2 in
// the CLI); any other exception, a crash, a sanitizer report, a hang or an
// allocation beyond libFuzzer's -rss_limit_mb is a finding. A loaded scenario
// must also survive its resolved echo: the echo is read back and must give
// the same echo again ("reproduces the run bit for bit", README).
// Build and run: scripts/fuzz.sh [seconds].
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "io/input_error.hpp"
#include "io/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string echo;
  try {
    const labrador::io::LoadedScenario loaded = labrador::io::load_scenario_text(text, "fuzz.toml");
    echo = labrador::io::resolved_scenario_toml(loaded.scenario, loaded.source);
  } catch (const labrador::io::InputError&) {
    return 0;  // refused: the expected outcome for almost every input
  }
  // Accepted: its echo must be accepted too and be a fixed point.
  // (The echo names its source in a comment: the same source, the same echo.)
  const labrador::io::LoadedScenario again = labrador::io::load_scenario_text(echo, "fuzz.toml");
  if (labrador::io::resolved_scenario_toml(again.scenario, again.source) != echo) std::abort();
  return 0;
}
