#include "server/web_assets.hpp"

#include <utility>

namespace labrador::server {

std::optional<std::string_view> find_web_file(std::string_view path) {
  for (const io::EmbeddedFile& f : web_files()) {
    if (f.path == path) return f.text;
  }
  return std::nullopt;
}

std::string_view content_type(std::string_view path) {
  constexpr std::pair<std::string_view, std::string_view> types[] = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".svg", "image/svg+xml"},
      {".json", "application/json"},
      {".png", "image/png"},
      {".ico", "image/x-icon"},
      {".toml", "text/plain; charset=utf-8"},
      {".csv", "text/csv; charset=utf-8"},
      {".h5", "application/x-hdf5"},
      {".txt", "text/plain; charset=utf-8"},
  };
  for (const auto& [extension, type] : types) {
    if (path.ends_with(extension)) return type;
  }
  return "application/octet-stream";
}

const std::string_view placeholder_page =
    "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>labrador workbench</title></head>\n"
    "<body><h1>labrador workbench</h1>\n"
    "<p>This build has no page yet (web/index.html was missing when it was built). The API is served: "
    "<a href=\"/api/version\">/api/version</a>, <a href=\"/api/schema\">/api/schema</a>, "
    "<a href=\"/api/library\">/api/library</a> (docs/workbench.md).</p>\n</body></html>\n";

}  // namespace labrador::server
