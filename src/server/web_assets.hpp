// server/web_assets.hpp — the workbench page compiled into the binary.
//
// Every file of web/ that the page ships (cmake/web_assets.cmake: not its
// npm manifest, node_modules or tests, but uPlot's two files from
// node_modules) is embedded at build time by cmake/embed_files.cmake, so
// `labrador serve` needs no installed files and no network. Paths are
// relative to web/ ("index.html", "node_modules/uplot/dist/uPlot.esm.js").
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "io/embedded_files.hpp"

namespace labrador::server {

std::span<const io::EmbeddedFile> web_files();
std::optional<std::string_view> find_web_file(std::string_view path);

// The Content-Type of a file by its extension (".js" → text/javascript, as
// ES modules need); application/octet-stream for any other.
std::string_view content_type(std::string_view path);

// Served at / while web/ has no index.html (the page not yet merged).
extern const std::string_view placeholder_page;

}  // namespace labrador::server
