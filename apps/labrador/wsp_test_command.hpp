// apps/labrador/wsp_test_command.hpp — `labrador wsp-test`: the EN 15595 WSP
// test programme (studies/wsp_test.hpp, docs/wsp.md §4) on a scenario's train.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace labrador::cli {

class WspTestCommand {
 public:
  explicit WspTestCommand(CLI::App& app);
  [[nodiscard]] bool chosen() const { return command_->parsed(); }
  // Runs the programme; returns the exit code (0 pass, 4 a case failed). Throws io::InputError, io::OutputError.
  [[nodiscard]] int run() const;

 private:
  CLI::App* command_ = nullptr;
  std::string scenario_ = "class158-low-adhesion-wsp";
  std::string criteria_ = "scenarios/wsp-tests/en15595.toml";
  std::string output_ = "results/wsp-test";
  unsigned threads_ = 0;
  bool force_ = false;
  bool quiet_ = false;
};

}  // namespace labrador::cli
