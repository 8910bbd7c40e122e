#include "wheelset/wsp_plugin.hpp"

#include <time.h>

#include <array>
#include <cstdio>
#include <utility>

namespace labrador {
namespace {

static_assert(static_cast<int>(WspValve::apply) == LABRADOR_WSP_APPLY &&
              static_cast<int>(WspValve::hold) == LABRADOR_WSP_HOLD &&
              static_cast<int>(WspValve::dump) == LABRADOR_WSP_DUMP);

std::atomic<WspPluginLoader> loader{nullptr};
std::atomic<WspPluginFaultHandler> fault_handler{nullptr};

constexpr std::size_t max_watched_threads = 256;
std::array<WspPluginCall, max_watched_threads> calls;

// A thread's slot, taken at its first call and freed when it ends.
struct CallSlot {
  WspPluginCall* call = nullptr;
  CallSlot() {
    for (WspPluginCall& c : calls) {
      bool expected = false;
      if (c.taken.compare_exchange_strong(expected, true)) {
        call = &c;
        return;
      }
    }
  }
  CallSlot(const CallSlot&) = delete;
  CallSlot& operator=(const CallSlot&) = delete;
  ~CallSlot() {
    if (call != nullptr) call->taken.store(false);
  }
};

thread_local CallSlot slot;

// "channel 3 at t = 12.340 s"
std::string where(std::size_t channel, double time) {
  char text[80];
  std::snprintf(text, sizeof text, "channel %zu at t = %.3f s", channel + 1, time);
  return text;
}

}  // namespace

void set_wsp_plugin_loader(WspPluginLoader l) noexcept { loader.store(l); }
WspPluginLoader wsp_plugin_loader() noexcept { return loader.load(); }
void set_wsp_plugin_fault_handler(WspPluginFaultHandler handler) noexcept { fault_handler.store(handler); }

std::shared_ptr<const WspPlugin> load_wsp_plugin(const WspPluginRequest& request) {
  const WspPluginLoader l = loader.load();
  if (l == nullptr)
    throw WspPluginHostNeeded("the WSP plug-in " + request.path + " needs a program that loads plug-ins");
  return l(request);
}

std::span<WspPluginCall> wsp_plugin_calls() noexcept { return calls; }

const WspPluginCall* wsp_plugin_call_here() noexcept {
  const WspPluginCall* c = slot.call;
  return c != nullptr && c->started_ns.load() != 0 ? c : nullptr;
}

std::int64_t wsp_plugin_clock_ns() noexcept {
  timespec t{};
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

WspPluginInstances::WspPluginInstances(WspPluginInstances&& other) noexcept
    : states_(std::move(other.states_)), owners_(std::move(other.owners_)), failure_(std::move(other.failure_)) {
  other.states_.clear();
  other.owners_.clear();
}

WspPluginInstances& WspPluginInstances::operator=(WspPluginInstances&& other) noexcept {
  if (this != &other) {
    destroy_all();
    states_ = std::move(other.states_);
    owners_ = std::move(other.owners_);
    failure_ = std::move(other.failure_);
    other.states_.clear();
    other.owners_.clear();
  }
  return *this;
}

WspPluginInstances::WspPluginInstances(const WspPluginInstances& other)
    : states_(other.states_.size(), nullptr), owners_(other.owners_.size()), failure_(other.failure_) {
  other.refuse_copy_of_states();
}

WspPluginInstances& WspPluginInstances::operator=(const WspPluginInstances& other) {
  if (this != &other) {
    other.refuse_copy_of_states();
    destroy_all();
    states_.assign(other.states_.size(), nullptr);
    owners_.assign(other.owners_.size(), nullptr);
    failure_ = other.failure_;
  }
  return *this;
}

void WspPluginInstances::refuse_copy_of_states() const {
  for (const void* state : states_) {
    if (state != nullptr) throw std::logic_error("a run with WSP plug-in states cannot be copied");
  }
}

WspPluginInstances::~WspPluginInstances() { destroy_all(); }

void WspPluginInstances::destroy_all() noexcept {
  for (std::size_t c = 0; c < states_.size(); ++c) {
    if (owners_[c] && states_[c] != nullptr) owners_[c]->table->destroy(states_[c]);
  }
  states_.clear();
  owners_.clear();
}

void WspPluginInstances::resize(std::size_t channels) {
  destroy_all();
  states_.assign(channels, nullptr);
  owners_.assign(channels, nullptr);
}

bool WspPluginInstances::create(const std::shared_ptr<const WspPlugin>& plugin, const labrador_wsp_channel_info& info,
                                const std::string& options, std::string& error) {
  std::array<char, 512> reason{};
  labrador_wsp_channel_info given = info;
  given.options = options.c_str();
  void* state = plugin->table->create(&given, reason.data(), reason.size());
  if (state == nullptr) {
    reason.back() = '\0';
    error = "WSP plug-in " + plugin->label() + " refused channel " + std::to_string(info.channel + 1) + ": " +
            (reason[0] != '\0' ? std::string(reason.data()) : std::string("its create() gave no state"));
    return false;
  }
  states_[info.channel] = state;
  owners_[info.channel] = plugin;
  return true;
}

void WspPluginInstances::fail(std::string message) {
  if (const WspPluginFaultHandler handler = fault_handler.load()) handler(message);
  if (failure_.empty()) failure_ = std::move(message);
}

WspValve wsp_plugin_sample(const WspPlugin& plugin, double budget, std::size_t channel, const labrador_wsp_sample& in,
                           WspPluginInstances& instances) noexcept {
  if (instances.failed()) return WspValve::apply;
  std::array<char, 512> error;  // not cleared: 512 bytes a call
  error[0] = '\0';
  labrador_wsp_output out{LABRADOR_WSP_APPLY};
  WspPluginCall* call = slot.call;
  const std::int64_t budget_ns = static_cast<std::int64_t>(budget * 1e9);
  const std::int64_t start = wsp_plugin_clock_ns();
  if (call != nullptr) {
    call->plugin.store(&plugin, std::memory_order_relaxed);
    call->channel.store(static_cast<std::uint32_t>(channel), std::memory_order_relaxed);
    call->time.store(in.time, std::memory_order_relaxed);
    call->budget_ns.store(budget_ns, std::memory_order_relaxed);
    call->started_ns.store(start, std::memory_order_release);
  }
  const int status = plugin.table->sample(instances.state(channel), &in, &out, error.data(), error.size());
  const std::int64_t elapsed = wsp_plugin_clock_ns() - start;
  if (call != nullptr) call->started_ns.store(0, std::memory_order_release);
  if (elapsed <= budget_ns && status == 0 && out.command >= LABRADOR_WSP_APPLY && out.command <= LABRADOR_WSP_DUMP) {
    return static_cast<WspValve>(out.command);
  }
  // The failure path: allocating here is fine, the run ends.
  try {
    std::string problem;
    if (elapsed > budget_ns) {
      char text[160];
      std::snprintf(text, sizeof text, "took %.3f s over one sample, more than its budget wsp.plugin_budget = %g s",
                    1e-9 * static_cast<double>(elapsed), budget);
      problem = text;
    } else if (status != 0) {
      error.back() = '\0';
      problem =
          "returned status " + std::to_string(status) + (error[0] != '\0' ? ": " + std::string(error.data()) : "");
    } else {
      problem =
          "returned the valve command " + std::to_string(out.command) + ", not one of 0 (apply), 1 (hold) or 2 (dump)";
    }
    instances.fail("WSP plug-in " + plugin.label() + " " + problem + " (" + where(channel, in.time) +
                   "); the run is abandoned");
  } catch (...) {
    instances.fail("a WSP plug-in failed (and its message could not be made)");
  }
  return WspValve::apply;
}

}  // namespace labrador
