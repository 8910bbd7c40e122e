// io/output_directory.hpp — writing a directory of outputs (results, the
// validation report) without ever losing a file labrador did not write.
//
// The rules (docs/cli.md):
// - A new or empty directory is written. A non-empty one is replaced only with
//   `--force`, and only if labrador wrote it: it holds a manifest
//   (`.labrador-manifest`: each file labrador wrote, with its size and
//   modification time) and nothing else, every file as labrador left it.
//   Anything else is refused, naming what was found.
// - The files are written into a temporary sibling `.NAME.labrador-tmp-PID-N`
//   and swapped into place in one step (Linux renameat2 RENAME_EXCHANGE), so
//   a run killed at any moment leaves the old or the new directory complete.
//   Where the file system cannot exchange, the old directory is first renamed
//   to `.NAME.labrador-old-PID-N` and the new one renamed into place; a kill
//   between the two renames leaves the old directory there, and the next
//   write into the parent puts it back.
// - The old directory is then removed file by file from its manifest: a file
//   created in it meanwhile is kept, in `NAME.kept-N` beside it, with a warning.
//   An empty target is only ever replaced by rename(2), which fails rather
//   than replace a directory that has gained a file.
// - Temporaries of a process that no longer runs (the PID in their name) are
//   cleaned by the next write into the same parent. PIDs are those of this
//   machine's PID namespace: a parent shared with other machines or
//   containers may keep a leftover until its PID is free here too.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace labrador::io {

// A directory that cannot be written, or one that may not be replaced.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The name of the manifest labrador writes into every output directory.
inline constexpr const char* manifest_name = ".labrador-manifest";

// Checks that `dir` may be written (before running, so bad output paths fail
// fast) and creates its parent. Throws OutputError.
void check_output_directory(const std::filesystem::path& dir, bool force);

// A file of an output directory: its name and what writes it, into a stream
// or, for a writer that must seek in its file (HDF5), at a path in the fresh
// temporary directory, where no file is yet; such a writer throws
// std::runtime_error saying why it failed.
struct OutputFile {
  std::string name;
  std::function<void(std::ostream&)> write;
  std::function<void(const std::filesystem::path&)> write_at = {};
};

// Writes `files` and the manifest into `dir` by the rules above. Throws
// OutputError and leaves `dir` as it was.
void write_directory(const std::filesystem::path& dir, bool force, const std::vector<OutputFile>& files);

}  // namespace labrador::io
