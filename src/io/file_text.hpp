// io/file_text.hpp — the text of a scenario file, read with a bound.
//
// A scenario is a small text file. Whatever path a user gives, reading it
// must end, and soon: a FIFO would block for ever, /dev/zero never ends, and
// a multi-gigabyte file would be read whole into memory before its first
// line is parsed. Only a regular file of at most max_scenario_file_bytes is
// read; anything else is refused as bad input, naming the file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace labrador::io {

// 16 MiB: the largest scenario of the library is a few kB; a scenario with
// every wheelset of a 1000-vehicle train written out is under 1 MiB.
inline constexpr std::size_t max_scenario_file_bytes = 16u << 20;

// Throws InputError (exit 2) when the path cannot be opened, is not a regular
// file or is larger than max_scenario_file_bytes.
std::string read_scenario_file_text(const std::filesystem::path& path);

}  // namespace labrador::io
