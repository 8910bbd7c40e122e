// bench/process_bench.cpp — what a whole process costs: labrador_bench_process.
//
//   labrador_bench_process [--runs N] -- COMMAND [ARGS...]
//   labrador_bench_process --exit
//
// Runs COMMAND N times (default 30), one after the other, with standard input,
// output and error on /dev/null, and prints one JSON line of medians over the
// runs:
//   cpu_ms       the child's user + system CPU time (wait4's rusage) [ms]
//   wall_ms      from spawning the child to its exit [ms]
//   page_faults  the child's minor page faults
//   runs, cpu_ms_min
// A run that fails (non-zero exit) stops the benchmark with its status, so a
// broken command is never timed. `--exit` returns at once: this executable is
// static like `labrador`, so timing `labrador_bench_process --exit` gives what
// starting any static process costs on this machine, the floor under any
// start-up (README "Performance").
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "numbers.hpp"

namespace {

using labrador::benchmarks::median;
using labrador::benchmarks::parse_number;

constexpr const char* usage =
    "usage: labrador_bench_process [--runs N] -- COMMAND [ARGS...]\n"
    "       labrador_bench_process --exit   (returns at once: the cost of a static process)\n";

struct Sample {
  double cpu_ms = 0.0;
  double wall_ms = 0.0;
  double page_faults = 0.0;
};

double milliseconds(const timeval& t) {
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_usec);
}

Sample run_once(char** command) {
  // posix_spawn (vfork-like, as a shell's exec of a command costs the new
  // process): a fork would charge the child for copying this one's page tables.
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  for (const int fd : {STDIN_FILENO, STDOUT_FILENO, STDERR_FILENO})
    posix_spawn_file_actions_addopen(&io, fd, "/dev/null", O_RDWR, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, command[0], &io, nullptr, command, environ);
  posix_spawn_file_actions_destroy(&io);
  if (spawned != 0) throw std::runtime_error(std::string(command[0]) + ": " + std::strerror(spawned));
  int status = 0;
  rusage child{};
  if (wait4(pid, &status, 0, &child) < 0) throw std::runtime_error(std::string("wait4: ") + std::strerror(errno));
  const auto end = std::chrono::steady_clock::now();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const bool exited = WIFEXITED(status);
    const std::string how = exited ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                   : "was killed by signal " + std::to_string(WTERMSIG(status));
    throw std::runtime_error(std::string(command[0]) + " " + how);
  }
  return {milliseconds(child.ru_utime) + milliseconds(child.ru_stime),
          std::chrono::duration<double, std::milli>(end - start).count(), static_cast<double>(child.ru_minflt)};
}

int bench(int argc, char** argv) {
  int runs = 30;
  int i = 1;
  for (; i < argc && std::string_view(argv[i]) != "--"; ++i) {
    if (std::string_view(argv[i]) == "--runs" && i + 1 < argc) {
      if (!parse_number(argv[++i], runs) || runs < 1) throw std::invalid_argument("--runs: a positive integer");
    } else {
      throw std::invalid_argument("unexpected argument '" + std::string(argv[i]) + "'");
    }
  }
  if (i + 1 >= argc) throw std::invalid_argument("no COMMAND after --");
  char** command = argv + i + 1;

  std::vector<double> cpu, wall, faults;
  for (int r = 0; r < runs; ++r) {
    const Sample s = run_once(command);
    cpu.push_back(s.cpu_ms);
    wall.push_back(s.wall_ms);
    faults.push_back(s.page_faults);
  }
  std::printf("{\"runs\":%d,\"cpu_ms\":%.3f,\"cpu_ms_min\":%.3f,\"wall_ms\":%.3f,\"page_faults\":%.0f}\n", runs,
              median(cpu), *std::min_element(cpu.begin(), cpu.end()), median(wall), median(faults));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string_view(argv[1]) == "--exit") return 0;
  try {
    return bench(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "labrador_bench_process: %s\n%s", e.what(), usage);
    return 2;
  }
}
