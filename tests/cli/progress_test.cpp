// The progress line of `labrador run` and Ctrl-C, through the real command
// line: a long run shows its progress on a terminal, not when stderr is a
// file and not with -q; Ctrl-C stops the run and nothing is written.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_support.hpp"

namespace labrador::cli_test {
namespace {

// A dry stop (43 s) at a 2 µs time step: some 20 million steps, about 10 s
// at 65 ns a wheelset-step (docs/performance.md) — far longer than the 2 s
// after which the progress line appears, or the 3 s the tests below wait;
// every test interrupts it. The time limit keeps it within the run-size
// limit (resource_limits.hpp).
const std::string long_run =
    "name = \"long\"\n[train]\npreset = \"class158-tare\"\n"
    "[environment]\ninitial_speed = \"90 mph\"\nbrake_demand = { demand = \"notch 3\" }\n"
    "[simulation]\ntime_step = 2e-6\ntime_limit = 60.0\n";

class CliProgress : public CliTest {
 protected:
  // Starts `labrador run <file> -o out <extra>` in work/ with stdout and
  // stderr on `fd`.
  pid_t start(const std::vector<std::string>& extra, int fd) {
    std::vector<std::string> args{"run", scenario("long.toml", long_run).string(), "-o", "out"};
    args.insert(args.end(), extra.begin(), extra.end());
    return start_labrador(args, fd);
  }
};

TEST_F(CliProgress, ALongRunShowsProgressOnATerminalAndCtrlCWritesNothing) {
  Pty pty;
  ASSERT_GE(pty.terminal, 0) << "no pseudo-terminal";
  const pid_t pid = start({}, pty.terminal);
  const std::string shown = pty.read_for(std::chrono::seconds(30), "s left");
  EXPECT_NE(shown.find("s left"), std::string::npos) << shown;
  EXPECT_NE(shown.find(" m/s "), std::string::npos) << shown;
  EXPECT_EQ(interrupt(pid), 130);
  EXPECT_NE(pty.read_for(std::chrono::seconds(1), "nothing written").find("nothing written"), std::string::npos);
  EXPECT_TRUE(entries(work()).empty()) << "an interrupted run writes nothing";
}

TEST_F(CliProgress, NoProgressWhenOutputIsNotATerminal) {
  const fs::path log = root_ / "log.txt";
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  const pid_t pid = start({}, fd);
  ::close(fd);
  std::this_thread::sleep_for(std::chrono::seconds(3));
  EXPECT_EQ(::waitpid(pid, nullptr, WNOHANG), 0) << "the run must still be going after 3 s";
  EXPECT_EQ(interrupt(pid), 130);
  const std::string text = read_text(log);
  EXPECT_EQ(text.find("left"), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  EXPECT_NE(text.find("nothing written"), std::string::npos) << text;
  EXPECT_TRUE(entries(work()).empty());
}

TEST_F(CliProgress, NoProgressWithQuietOnATerminal) {
  Pty pty;
  ASSERT_GE(pty.terminal, 0) << "no pseudo-terminal";
  const pid_t pid = start({"-q"}, pty.terminal);
  const std::string shown = pty.read_for(std::chrono::seconds(3));
  EXPECT_EQ(interrupt(pid), 130);
  EXPECT_EQ(shown.find("left"), std::string::npos) << shown;
}

}  // namespace
}  // namespace labrador::cli_test
