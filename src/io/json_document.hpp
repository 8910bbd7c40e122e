// io/json_document.hpp — JSON text ⇄ document tree (io/document.hpp).
//
// JSON has no infinity, and no quantity needs one: a non-finite default (the
// open ends of track segments) is left out of the echo (io/document_writer.hpp);
// a tree that holds ±∞ anyway is written with the strings "inf" and "-inf".
#pragma once

#include <string>
#include <string_view>

#include "io/document.hpp"

namespace labrador::io {

// Throws InputError (file:line:column of the syntax error).
Node parse_json_document(std::string_view text, const std::string& source);

// A document as indented JSON, floats in their shortest round-trip form.
std::string json_text(const Node& document);

}  // namespace labrador::io
