// io/embedded_files.hpp — the scenario library compiled into the binary.
//
// Every scenario file under scenarios/ (the built-in default scenario, the
// train presets, the library and its studies, with the measured runs those
// calibrate against, and the WSP test programmes) is embedded at build time
// by cmake/embed_files.cmake, so the executable needs no installed data files.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace labrador::io {

struct EmbeddedFile {
  std::string_view path;  // relative to scenarios/, e.g. "presets/class158-tare.toml"
  std::string_view text;
};

std::span<const EmbeddedFile> embedded_files();
std::optional<std::string_view> find_embedded_file(std::string_view path);

}  // namespace labrador::io
