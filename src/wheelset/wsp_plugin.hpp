// wheelset/wsp_plugin.hpp — a plug-in WSP controller (wsp.controller = "plugin") as a run calls it.
//
// The plug-in is a shared library with the C ABI of
// include/labrador/wsp_controller.h (docs/wsp.md "Plug-in controllers").
// Loading it needs a dynamically linked program: the host (plugin_host/,
// linked into labrador-study and the Python module) installs the loader
// below; the static `labrador` has none, and compile() then throws
// WspPluginHostNeeded, on which labrador hands its command line over to
// labrador-study.
//
// Every call is checked: the command must be one of the ABI's valve values,
// the status 0 and the call no longer than `wsp.plugin_budget` of wall time.
// A call that fails ends the run (wsp_plugin_fault): the host's fault handler
// decides how (labrador-study prints the message and ends the process, so no
// output is written; without a handler the run's State keeps the message and
// Simulation ends the run, for the Python module to raise). A call that
// never returns, or crashes, is the host's to catch: it sees which plug-in,
// channel and time each thread is in through wsp_plugin_calls().
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "labrador/wsp_controller.h"
#include "wheelset/wsp_valves.hpp"

namespace labrador {

// A loaded plug-in: its table and what a message names it by. Shared by every
// Model compiled from scenarios that name the same library.
struct WspPlugin {
  std::string name;  // the table's name
  std::string path;  // the library's file
  const labrador_wsp_controller* table = nullptr;
  std::shared_ptr<void> library;  // keeps it loaded
  // How messages name it: 'NAME' (PATH).
  [[nodiscard]] std::string label() const { return "'" + name + "' (" + path + ")"; }
};

// What a scenario asks of the loader.
struct WspPluginRequest {
  std::string path;  // absolute, or relative to the working directory
};

// Loads (or finds loaded) the library of a request; throws std::runtime_error
// naming the library and what was expected.
using WspPluginLoader = std::shared_ptr<const WspPlugin> (*)(const WspPluginRequest&);
// The host's loader; none in the static labrador.
void set_wsp_plugin_loader(WspPluginLoader loader) noexcept;
[[nodiscard]] WspPluginLoader wsp_plugin_loader() noexcept;

// A scenario with a plug-in, compiled by a program that cannot load one.
class WspPluginHostNeeded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The plug-in of `request` through the host's loader. Throws
// WspPluginHostNeeded without one, std::runtime_error when it cannot load it.
[[nodiscard]] std::shared_ptr<const WspPlugin> load_wsp_plugin(const WspPluginRequest& request);

// What the host does with a failed call (or a refused `create` at the start
// of a run): `message` names the plug-in, the channel (1-based) and the time.
using WspPluginFaultHandler = void (*)(const std::string& message);
void set_wsp_plugin_fault_handler(WspPluginFaultHandler handler) noexcept;

// The plug-in states of one run's channels, made by each channel's `create`
// and given back to its `destroy`; a channel without a plug-in has none. A
// plug-in's state cannot be copied, so a State is copied (a benchmark's
// restart, without allocating) only while it holds none: else
// std::logic_error.
class WspPluginInstances {
 public:
  WspPluginInstances() = default;
  WspPluginInstances(WspPluginInstances&& other) noexcept;
  WspPluginInstances& operator=(WspPluginInstances&& other) noexcept;
  WspPluginInstances(const WspPluginInstances& other);
  WspPluginInstances& operator=(const WspPluginInstances& other);
  ~WspPluginInstances();

  // Sized for `channels` channels, none with a plug-in yet.
  void resize(std::size_t channels);
  // Channel `info.channel`'s `create`. False with `error` when it refused.
  bool create(const std::shared_ptr<const WspPlugin>& plugin, const labrador_wsp_channel_info& info,
              const std::string& options, std::string& error);

  [[nodiscard]] void* state(std::size_t channel) const noexcept { return states_[channel]; }
  // Set once a call has failed (and the host's handler returned, or there is none).
  [[nodiscard]] bool failed() const noexcept { return !failure_.empty(); }
  [[nodiscard]] const std::string& failure() const noexcept { return failure_; }
  // Ends the run's plug-in calls with `message`: the host's fault handler
  // first, then kept here (the first message only).
  void fail(std::string message);

 private:
  void destroy_all() noexcept;
  void refuse_copy_of_states() const;

  std::vector<void*> states_;
  std::vector<std::shared_ptr<const WspPlugin>> owners_;  // per channel, null without a plug-in
  std::string failure_;
};

// The valve command of one sample of `channel`'s plug-in; apply once the
// run's plug-ins have failed. Checks the call as above.
[[nodiscard]] WspValve wsp_plugin_sample(const WspPlugin& plugin, double budget, std::size_t channel,
                                         const labrador_wsp_sample& in, WspPluginInstances& instances) noexcept;

// A thread's call in progress, for the host's watchdog and crash handler.
struct WspPluginCall {
  std::atomic<bool> taken{false};           // a thread holds this slot
  std::atomic<std::int64_t> started_ns{0};  // steady clock at the call's start; 0: not in a call
  std::atomic<std::int64_t> budget_ns{0};   // wsp.plugin_budget
  std::atomic<const WspPlugin*> plugin{nullptr};
  std::atomic<std::uint32_t> channel{0};  // 0-based
  std::atomic<double> time{0.0};          // t [s]
};
// One slot per thread that has called a plug-in and not ended (at most 256 at
// once: a thread beyond them is not watched).
[[nodiscard]] std::span<WspPluginCall> wsp_plugin_calls() noexcept;
// The calling thread's slot, or null when it is not in a plug-in call.
[[nodiscard]] const WspPluginCall* wsp_plugin_call_here() noexcept;
// The steady clock, as WspPluginCall counts it [ns].
[[nodiscard]] std::int64_t wsp_plugin_clock_ns() noexcept;

}  // namespace labrador
