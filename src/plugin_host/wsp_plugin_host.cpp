#include "plugin_host/wsp_plugin_host.hpp"

#include <dlfcn.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace labrador::plugin_host {
namespace {

namespace fs = std::filesystem;

std::atomic<bool> guarded{false};
int fault_exit_code = 3;

// --- Messages written from a signal handler or the watchdog: no allocation.

void write_text(const char* text) noexcept {
  std::size_t left = std::strlen(text);
  while (left > 0) {
    const ssize_t n = ::write(STDERR_FILENO, text, left);
    if (n <= 0) return;
    text += n;
    left -= static_cast<std::size_t>(n);
  }
}

// x ≥ 0 with three decimals, e.g. "12.345".
void write_decimal(double x) noexcept {
  char text[32];
  auto milli = static_cast<unsigned long long>(x * 1000.0 + 0.5);
  char* p = text + sizeof text - 1;
  *p = '\0';
  for (int digit = 0; digit < 3; ++digit, milli /= 10) *--p = static_cast<char>('0' + milli % 10);
  *--p = '.';
  do {
    *--p = static_cast<char>('0' + milli % 10);
    milli /= 10;
  } while (milli > 0 && p > text);
  write_text(p);
}

void write_integer(unsigned long long n) noexcept {
  char text[24];
  char* p = text + sizeof text - 1;
  *p = '\0';
  do {
    *--p = static_cast<char>('0' + n % 10);
    n /= 10;
  } while (n > 0);
  write_text(p);
}

// "labrador: WSP plug-in 'NAME' (PATH) <what> (channel C at t = T s); the run is abandoned, nothing written"
// The first fault's thread writes its message and ends the process; another
// thread's fault meanwhile (a study runs on all cores) waits for that end.
std::atomic<bool> abandoning{false};

void wait_for_the_end_if_another_abandons() noexcept {
  if (abandoning.exchange(true)) {
    for (;;) ::pause();
  }
}

[[noreturn]] void abandon(const WspPluginCall& call, const char* what, double budget) noexcept {
  wait_for_the_end_if_another_abandons();
  const WspPlugin* plugin = call.plugin.load();
  write_text("labrador: WSP plug-in '");
  write_text(plugin != nullptr ? plugin->name.c_str() : "?");
  write_text("' (");
  write_text(plugin != nullptr ? plugin->path.c_str() : "?");
  write_text(") ");
  write_text(what);
  if (budget > 0.0) {
    write_decimal(budget);
    write_text(" s");
  }
  write_text(" (channel ");
  write_integer(call.channel.load() + 1ull);
  write_text(" at t = ");
  write_decimal(call.time.load());
  write_text(" s); the run is abandoned, nothing written\n");
  ::_exit(fault_exit_code);
}

void on_crash(int signal, siginfo_t*, void*) {
  if (const WspPluginCall* call = wsp_plugin_call_here()) {
    const char* what = signal == SIGSEGV  ? "crashed: SIGSEGV, an invalid memory access"
                       : signal == SIGBUS ? "crashed: SIGBUS, an invalid memory access"
                       : signal == SIGFPE ? "crashed: SIGFPE, an arithmetic fault"
                       : signal == SIGILL ? "crashed: SIGILL, an illegal instruction"
                                          : "aborted (SIGABRT)";
    abandon(*call, what, 0.0);
  }
  // Not a plug-in's: the default action, as if this handler were not there.
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

void install_crash_handlers() {
  struct sigaction action {};
  action.sa_sigaction = on_crash;
  action.sa_flags = SA_SIGINFO | SA_NODEFER;
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::sigaction(signal, &action, nullptr);
}

// The hang guard: a call in progress for longer than its budget (its thread
// is stuck in it, so the check after the call never comes).
[[noreturn]] void watch_calls() {
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const std::int64_t now = wsp_plugin_clock_ns();
    for (const WspPluginCall& call : wsp_plugin_calls()) {
      const std::int64_t started = call.started_ns.load(std::memory_order_acquire);
      const std::int64_t budget = call.budget_ns.load(std::memory_order_relaxed);
      if (started != 0 && now - started > budget) {
        abandon(call, "did not return within its budget wsp.plugin_budget = ", 1e-9 * static_cast<double>(budget));
      }
    }
  }
}

// With the first plug-in loaded, not before: a program that loads none keeps
// its own crash handling (a sanitizer's, in the CI's sanitizer build).
void start_guard() {
  static std::once_flag started;
  std::call_once(started, [] {
    install_crash_handlers();
    std::thread(watch_calls).detach();
  });
}

void on_fault(const std::string& message) {
  wait_for_the_end_if_another_abandons();
  const std::string line = "labrador: " + message + ", nothing written\n";
  write_text(line.c_str());
  ::_exit(fault_exit_code);
}

// --- The loader.

std::mutex loaded_mutex;
std::map<std::string, std::weak_ptr<const WspPlugin>> loaded;  // by canonical path

[[noreturn]] void refuse(const std::string& path, const std::string& problem) {
  throw std::runtime_error("the WSP plug-in " + path + " " + problem);
}

}  // namespace

std::shared_ptr<const WspPlugin> load_wsp_plugin_library(const WspPluginRequest& request) {
  std::error_code ec;
  const fs::path file = fs::canonical(request.path, ec);
  if (ec || !fs::is_regular_file(file)) {
    refuse(request.path, "does not exist: expected a shared library (.so) with labrador's WSP controller ABI");
  }
  const std::lock_guard<std::mutex> lock(loaded_mutex);
  if (const auto known = loaded[file.string()].lock()) return known;

  // Only the entry symbol is looked up, and resolved now: a library that
  // lacks a symbol it needs fails here, not in the middle of a run.
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    refuse(request.path, std::string("cannot be loaded as a shared library (") + (why ? why : "dlopen failed") + ")");
  }
  std::shared_ptr<void> library(handle, [](void* h) { ::dlclose(h); });
  void* entry = ::dlsym(handle, LABRADOR_WSP_ENTRY_SYMBOL);
  if (entry == nullptr) {
    refuse(request.path,
           "has no symbol " LABRADOR_WSP_ENTRY_SYMBOL ": not a labrador WSP plug-in (see labrador/wsp_controller.h)");
  }
  labrador_wsp_controller_entry_fn entry_fn = nullptr;
  static_assert(sizeof entry_fn == sizeof entry);
  std::memcpy(&entry_fn, &entry, sizeof entry);
  const labrador_wsp_controller* table = entry_fn();
  if (table == nullptr) refuse(request.path, LABRADOR_WSP_ENTRY_SYMBOL "() returned no controller table");
  if (table->abi_version != LABRADOR_WSP_ABI_VERSION) {
    refuse(request.path, "has ABI version " + std::to_string(table->abi_version) + ", expected " +
                             std::to_string(LABRADOR_WSP_ABI_VERSION) + " (LABRADOR_WSP_ABI_VERSION of this labrador)");
  }
  for (const auto& [function, missing] :
       {std::pair{"create", table->create == nullptr}, std::pair{"destroy", table->destroy == nullptr},
        std::pair{"sample", table->sample == nullptr}}) {
    if (missing) refuse(request.path, std::string("has no ") + function + " function in its controller table");
  }
  auto plugin = std::make_shared<WspPlugin>();
  plugin->name = table->name != nullptr && table->name[0] != '\0' ? table->name : file.stem().string();
  plugin->path = file.string();
  plugin->table = table;
  plugin->library = std::move(library);
  loaded[file.string()] = plugin;
  if (guarded.load()) start_guard();
  return plugin;
}

void install_wsp_plugin_guard(int exit_code) {
  fault_exit_code = exit_code;
  guarded.store(true);
  set_wsp_plugin_loader(&load_wsp_plugin_library);
  set_wsp_plugin_fault_handler(&on_fault);
}

}  // namespace labrador::plugin_host
