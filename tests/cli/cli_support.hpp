// tests/cli/cli_support.hpp — running the real `labrador` executable from tests.
//
// The executable is $LABRADOR_EXE (set by CTest). Each test gets its own
// directory under the system temporary directory, so tests may run in
// parallel (ctest -j):
//   <root>/in/    scenario files written by the test
//   <root>/work/  the command's working directory, and where outputs go
//   <root>/stdout.txt, <root>/stderr.txt
// and the whole tree is removed when the test ends.
#pragma once

#include <gtest/gtest.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace labrador::cli_test {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;  // -1: did not exit normally
  std::string out;
  std::string err;
};

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// Single-quoted for /bin/sh.
inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

// Names of the entries of a directory (not recursive).
inline std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) names.insert(e.path().filename().string());
  return names;
}

// Lines of `text` that contain `needle`.
inline std::vector<std::string> lines_with(const std::string& text, const std::string& needle) {
  std::vector<std::string> found;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.find(needle) != std::string::npos) found.push_back(line);
  }
  return found;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* exe = std::getenv("LABRADOR_EXE");
    ASSERT_NE(exe, nullptr) << "LABRADOR_EXE is not set (run the tests through ctest)";
    exe_ = exe;
    ASSERT_TRUE(fs::is_regular_file(exe_)) << exe_;

    static std::atomic<int> counter{0};
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "-" + info->name();
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    root_ = fs::temp_directory_path() / ("labrador-" + name + "-" + std::to_string(::getpid()) + "-" +
                                         std::to_string(counter++) + "-" + std::to_string(stamp));
    fs::create_directories(root_ / "in");
    fs::create_directories(root_ / "work");
  }

  void TearDown() override {
    std::error_code ec;
    if (!root_.empty()) fs::remove_all(root_, ec);
  }

  [[nodiscard]] fs::path in() const { return root_ / "in"; }
  [[nodiscard]] fs::path work() const { return root_ / "work"; }

  // Writes a scenario file into in/ and returns its absolute path.
  fs::path scenario(const std::string& name, const std::string& text) const {
    const fs::path p = in() / name;
    write_text(p, text);
    return p;
  }

  // Runs `labrador <args>` in work/, capturing stdout and stderr; `env`
  // ("NAME=value …") is set for the command only.
  CommandResult labrador(const std::string& args, const std::string& env = "") const {
    return command(exe_, args, env);
  }

  // The same with labrador-test-non-finite, built beside labrador
  // (tests/CMakeLists.txt): every run it starts ends non-finite.
  CommandResult labrador_with_non_finite_runs(const std::string& args) const {
    return command(exe_.parent_path() / "labrador-test-non-finite", args, "");
  }

  // Starts `labrador <args>` in work/ with stdout and stderr on `fd`.
  pid_t start_labrador(std::vector<std::string> args, int fd) const {
    args.insert(args.begin(), exe_.string());
    const pid_t pid = ::fork();
    if (pid == 0) {
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      if (::chdir(work().c_str()) != 0 || ::dup2(fd, 1) < 0 || ::dup2(fd, 2) < 0) ::_exit(127);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    return pid;
  }

  // Sends Ctrl-C's signal and returns the exit code (-1: did not exit normally).
  static int interrupt(pid_t pid) {
    ::kill(pid, SIGINT);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path exe_;
  fs::path root_;

 private:
  CommandResult command(const fs::path& exe, const std::string& args, const std::string& env) const {
    const fs::path out = root_ / "stdout.txt";
    const fs::path err = root_ / "stderr.txt";
    const std::string cmd = "cd " + quoted(work().string()) + " && " + env + " " + quoted(exe.string()) + " " + args +
                            " >" + quoted(out.string()) + " 2>" + quoted(err.string());
    const int status = std::system(cmd.c_str());
    CommandResult r;
    if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
  }
};

// A pseudo-terminal: the child writes to `terminal`, the test reads `reader`.
struct Pty {
  int reader = -1;
  int terminal = -1;
  Pty() {
    reader = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (reader < 0 || ::grantpt(reader) != 0 || ::unlockpt(reader) != 0) return;
    terminal = ::open(::ptsname(reader), O_RDWR | O_NOCTTY);
  }
  ~Pty() {
    if (terminal >= 0) ::close(terminal);
    if (reader >= 0) ::close(reader);
  }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;

  // What the child wrote, read for up to `wait`, or until `until` appears.
  std::string read_for(std::chrono::milliseconds wait, const std::string& until = "") {
    std::string text;
    const auto end = std::chrono::steady_clock::now() + wait;
    while (std::chrono::steady_clock::now() < end && (until.empty() || text.find(until) == std::string::npos)) {
      pollfd p{reader, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      char buffer[4096];
      const ssize_t n = ::read(reader, buffer, sizeof buffer);
      if (n <= 0) break;
      text.append(buffer, static_cast<std::size_t>(n));
    }
    return text;
  }
};

}  // namespace labrador::cli_test
