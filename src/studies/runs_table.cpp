#include "studies/runs_table.hpp"

#include <cstring>
#include <fstream>
#include <stdexcept>

namespace labrador::studies {
namespace {

std::FILE* open_spool() {
  std::FILE* f = std::tmpfile();
  if (f == nullptr) throw std::runtime_error("cannot create a temporary file for the study's runs");
  return f;
}

void put(std::FILE* f, std::string_view line) {
  if (std::fwrite(line.data(), 1, line.size(), f) != line.size() || std::fputc('\n', f) == EOF)
    throw std::runtime_error("cannot write the study's runs to a temporary file (disk full?)");
}

// The line of `in` at `at`, and where the next one starts.
std::string line_at(std::ifstream& in, std::streamoff& at) {
  in.seekg(at);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("a resumed study's runs.csv changed while it ran");
  at = in.tellg();
  return line;
}

}  // namespace

RunsTable::RunsTable(std::string header, std::size_t runs)
    : header_(std::move(header)), spool_(open_spool(), std::fclose), from_file_(runs) {}

void RunsTable::resume_from(std::filesystem::path file, std::vector<unsigned char> from_file) {
  const std::lock_guard lock(mutex_);
  std::ifstream in(file, std::ios::binary);
  std::string header;
  std::getline(in, header);
  file_ = std::move(file);
  file_at_ = in.tellg();
  from_file_ = std::move(from_file);
  write_ready();
}

void RunsTable::add(std::size_t run, std::string row) {
  const std::lock_guard lock(mutex_);
  early_.emplace(run, std::move(row));
  write_ready();
}

void RunsTable::write_ready() {
  std::ifstream in;
  for (; next_ < from_file_.size(); ++next_) {
    if (const auto it = early_.find(next_); it != early_.end()) {
      put(spool_.get(), it->second);
      early_.erase(it);
    } else if (from_file_[next_]) {
      if (!in.is_open()) in.open(file_, std::ios::binary);
      put(spool_.get(), line_at(in, file_at_));
    } else {
      return;
    }
  }
}

void RunsTable::read_lines(const std::function<void(std::string_view line)>& line) const {
  const std::lock_guard lock(mutex_);
  line(header_);
  std::FILE* f = spool_.get();
  if (std::fflush(f) != 0 || std::fseek(f, 0, SEEK_SET) != 0)
    throw std::runtime_error("cannot read back the study's runs from their temporary file");
  std::string text;
  char buf[1 << 16];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) {
    for (std::size_t at = 0; at < n;) {
      const char* end = static_cast<const char*>(std::memchr(buf + at, '\n', n - at));
      if (end == nullptr) {
        text.append(buf + at, n - at);
        break;
      }
      text.append(buf + at, static_cast<std::size_t>(end - (buf + at)));
      line(text);
      text.clear();
      at = static_cast<std::size_t>(end - buf) + 1;
    }
  }
  std::fseek(f, 0, SEEK_END);
  // The rows not yet in the spool: those behind an unfinished run.
  std::ifstream in;
  std::streamoff at = file_at_;
  for (std::size_t i = next_; i < from_file_.size(); ++i) {
    if (const auto it = early_.find(i); it != early_.end()) {
      line(it->second);
    } else if (from_file_[i]) {
      if (!in.is_open()) in.open(file_, std::ios::binary);
      line(line_at(in, at));
    }
  }
}

}  // namespace labrador::studies
