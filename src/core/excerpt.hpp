// core/excerpt.hpp — user text quoted in a message, cut to a readable length.
//
// A scenario may hold a megabyte-long string where a unit or a name was
// meant; quoting it whole would make the message as long. Messages quote
// user text through excerpt(), so every message stays a line or two.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace labrador {

inline constexpr std::size_t excerpt_length = 60;  // characters (code points)

// `text` itself when it has at most `max_chars` code points, else its first
// `max_chars` code points followed by "…" (never splitting a UTF-8 sequence).
std::string excerpt(std::string_view text, std::size_t max_chars = excerpt_length);

}  // namespace labrador
