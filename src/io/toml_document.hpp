// io/toml_document.hpp — TOML text ⇄ document tree (io/document.hpp).
#pragma once

#include <string>
#include <string_view>

#include "io/document.hpp"

namespace labrador::io {

// Throws InputError (file:line:column) on a syntax error.
Node parse_toml_document(std::string_view text, const std::string& source);

// A table as TOML, every float in its shortest round-trip form.
std::string toml_text(const Node& table);

}  // namespace labrador::io
