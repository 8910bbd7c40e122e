#include "io/file_text.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "io/input_error.hpp"

namespace labrador::io {
namespace {

[[noreturn]] void refuse(const std::filesystem::path& path, std::string problem, std::string expected) {
  InputProblem p;
  p.file = path.string();
  p.problem = std::move(problem);
  p.expected = std::move(expected);
  throw InputError({p});
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Closes the descriptor on every way out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_scenario_file_text(const std::filesystem::path& path) {
  constexpr const char* expected = "a readable scenario file (TOML, or JSON if it ends in .json)";
  // O_NONBLOCK: opening a FIFO must not wait for a writer. What is checked
  // is the opened file itself (fstat), so it cannot be swapped in between.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) refuse(path, std::string("cannot read the file: ") + std::strerror(errno), expected);
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) refuse(path, std::string("cannot read the file: ") + std::strerror(errno), expected);
  if (!S_ISREG(st.st_mode))
    refuse(path, std::string("this is ") + kind_of(st.st_mode), expected + std::string(", a regular file"));
  const std::size_t limit = max_scenario_file_bytes;
  const std::string at_most = "a scenario file of at most " + std::to_string(limit >> 20) + " MiB";
  if (static_cast<std::uintmax_t>(st.st_size) > limit) {
    refuse(path, "the file has " + std::to_string(st.st_size) + " bytes", at_most);
  }
  // Read at most one byte more than the limit: a file that grows while it is
  // read is refused too, rather than read without end.
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      refuse(path, std::string("cannot read the file: ") + std::strerror(errno), expected);
    }
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > limit) refuse(path, "the file grew while it was read", at_most);
  }
  return text;
}

}  // namespace labrador::io
