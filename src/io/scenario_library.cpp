#include "io/scenario_library.hpp"

#include <algorithm>
#include <sstream>

#include <toml++/toml.h>

#include "core/suggest.hpp"
#include "io/embedded_files.hpp"

namespace labrador::io {
namespace {

struct Folder {
  std::string_view prefix;  // under scenarios/
  LibraryKind kind;
  bool keep_prefix;  // in the name
};

constexpr Folder folders[] = {
    {"presets/", LibraryKind::preset, false},       {"library/", LibraryKind::scenario, false},
    {"validation/", LibraryKind::validation, true}, {"benchmark/", LibraryKind::benchmark, true},
    {"studies/", LibraryKind::study, true},
};

// The first sentence of the comment block that opens a file.
std::string leading_comment(std::string_view text) {
  std::string comment;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line) && line.rfind('#', 0) == 0;) {
    const std::size_t start = line.find_first_not_of("# ");
    if (start == std::string::npos) break;
    if (!comment.empty()) comment += ' ';
    comment += line.substr(start);
  }
  const std::size_t stop = comment.find(". ");
  return stop == std::string::npos ? comment : comment.substr(0, stop + 1);
}

std::string title_of(std::string_view text) {
  try {
    const toml::table root = toml::parse(text);
    if (const auto name = root["name"].value<std::string>()) return *name;
  } catch (const toml::parse_error&) {
    // A shipped file that does not parse is reported when it is run; its comment is its title.
  }
  return leading_comment(text);
}

LibraryEntry entry_of(const EmbeddedFile& f) {
  LibraryEntry e;
  e.path = f.path;
  e.text = f.text;
  e.title = title_of(f.text);
  std::string_view name = f.path.substr(0, f.path.size() - 5);  // without ".toml"
  e.kind = LibraryKind::scenario;                               // default.toml, at the top
  for (const Folder& folder : folders) {
    if (!name.starts_with(folder.prefix)) continue;
    e.kind = folder.kind;
    if (!folder.keep_prefix) name.remove_prefix(folder.prefix.size());
  }
  e.name = std::string(name);
  return e;
}

}  // namespace

std::vector<LibraryEntry> library_entries() {
  std::vector<LibraryEntry> entries;
  for (const EmbeddedFile& f : embedded_files()) {
    // wsp-tests/ holds test programmes (`labrador wsp-test --criteria`), not scenarios.
    if (f.path.ends_with(".toml") && !f.path.starts_with("wsp-tests/")) entries.push_back(entry_of(f));
  }
  // Presets, scenarios (the default first), validation cases, benchmarks.
  std::sort(entries.begin(), entries.end(), [](const LibraryEntry& a, const LibraryEntry& b) {
    if (a.kind != b.kind) return a.kind < b.kind;
    if ((a.name == "default") != (b.name == "default")) return a.name == "default";
    return a.name < b.name;
  });
  return entries;
}

const LibraryEntry* find_library_entry(std::string_view name) {
  static const std::vector<LibraryEntry> entries = library_entries();
  const auto it = std::find_if(entries.begin(), entries.end(), [&](const LibraryEntry& e) { return e.name == name; });
  return it == entries.end() ? nullptr : &*it;
}

const LibraryEntry* find_renamed_library_entry(std::string_view name) {
  static const std::vector<LibraryEntry> entries = library_entries();
  const auto it = std::find_if(entries.begin(), entries.end(), [&](const LibraryEntry& e) {
    return e.path.size() == name.size() + 5 && e.path.starts_with(name) && e.path.ends_with(".toml") && e.name != name;
  });
  return it == entries.end() ? nullptr : &*it;
}

std::string runnable_names() {
  std::string names;
  for (const LibraryEntry& e : library_entries()) {
    if (e.kind == LibraryKind::preset) continue;
    if (!names.empty()) names += ", ";
    names += e.name;
  }
  return names;
}

std::optional<std::string> closest_library_name(std::string_view name, std::initializer_list<LibraryKind> kinds) {
  ClosestName closest(name);
  for (const LibraryEntry& e : library_entries()) {
    if (std::find(kinds.begin(), kinds.end(), e.kind) != kinds.end()) closest.consider(e.name);
  }
  return closest.best();
}

}  // namespace labrador::io
