#include "io/embedded_files.hpp"

namespace labrador::io {

std::optional<std::string_view> find_embedded_file(std::string_view path) {
  for (const EmbeddedFile& f : embedded_files()) {
    if (f.path == path) return f.text;
  }
  return std::nullopt;
}

}  // namespace labrador::io
