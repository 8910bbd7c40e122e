#include "simulation/output_selection.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <string_view>

#include "core/suggest.hpp"
#include "simulation/signals.hpp"

namespace labrador {
namespace {

constexpr std::string_view syntax =
    "SIGNAL, * or PLACE.SIGNAL with PLACE wsN, wsN-M, ws*, vehN, vehN-M or veh* and SIGNAL a name or *";

const char* scope_name(SignalScope s) {
  switch (s) {
    case SignalScope::train:
      return "train";
    case SignalScope::vehicle:
      return "vehicle";
    case SignalScope::wheelset:
      return "wheelset";
  }
  return "unknown";
}

std::string_view prefix(SignalScope s) { return s == SignalScope::vehicle ? "veh" : "ws"; }

std::size_t place_count(const Model& m, SignalScope s) {
  switch (s) {
    case SignalScope::train:
      return 1;
    case SignalScope::vehicle:
      return m.vehicles.size();
    case SignalScope::wheelset:
      return m.wheelsets.size();
  }
  return 0;
}

std::string column_name(const Signal& s, std::size_t place) {
  if (s.scope == SignalScope::train) return std::string(s.name);
  return std::string(prefix(s.scope)) + std::to_string(place + 1) + "." + std::string(s.name);
}

// "train: position, speed, …; vehicle: gradient, …; wheelset: …"
std::string signal_names() {
  std::string out;
  for (const SignalScope scope : {SignalScope::train, SignalScope::vehicle, SignalScope::wheelset}) {
    out.append(out.empty() ? "" : "; ").append(scope_name(scope)).append(":");
    const char* sep = " ";
    for (const Signal& s : signals()) {
      if (s.scope != scope) continue;
      out.append(sep).append(s.name);
      sep = ", ";
    }
  }
  return out;
}

// Vehicles or wheelsets [first, last], 0-based.
struct Places {
  SignalScope scope = SignalScope::wheelset;
  std::size_t first = 0;
  std::size_t last = 0;
};

class Selector {
 public:
  Selector(const Model& m, const std::string& path) : m_(m), path_(path) {
    for (const Signal& s : signals()) chosen_.emplace_back(place_count(m, s.scope), false);
  }

  void add(std::size_t i, std::string_view pattern) {
    index_ = i;
    pattern_ = pattern;
    const std::size_t dot = pattern.find('.');
    if (dot == std::string_view::npos) {
      if (pattern == "*") {
        for (std::vector<bool>& c : chosen_) c.assign(c.size(), true);
        return;
      }
      const Signal& s = signal(pattern);
      mark(s, 0, place_count(m_, s.scope) - 1);
      return;
    }
    const Places p = places(pattern.substr(0, dot));
    const std::string_view name = pattern.substr(dot + 1);
    if (name == "*") {
      for (const Signal& s : signals()) {
        if (s.scope != SignalScope::train) mark_at(s, p);
      }
      return;
    }
    const Signal& s = signal(name);
    const std::string n(name);
    if (s.scope == SignalScope::train) {
      fail("a vehicle or wheelset signal after the place (" + n + " is a train signal: write \"" + n + "\")");
    }
    if (s.scope == SignalScope::vehicle && p.scope == SignalScope::wheelset) {
      fail("a wheelset signal after a wheelset (" + n + " is a vehicle signal: address it by vehicle, e.g. \"veh1." +
           n + "\")");
    }
    mark_at(s, p);
  }

  // Takes signal `name` out of the selection at every place.
  void drop(std::string_view name) {
    const Signal* s = find_signal(name);
    if (s != nullptr) chosen_[static_cast<std::size_t>(s - signals().data())].assign(place_count(m_, s->scope), false);
  }

  [[nodiscard]] std::vector<Column> columns() const {
    std::vector<Column> out;
    const std::span<const Signal> all = signals();
    for (std::size_t k = 0; k < all.size(); ++k) {
      for (std::size_t place = 0; place < chosen_[k].size(); ++place) {
        if (chosen_[k][place]) out.push_back({column_name(all[k], place), &all[k], place});
      }
    }
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& expected, const std::string& suggestion = {}) const {
    throw ScenarioError(path_ + "[" + std::to_string(index_) + "]",
                        expected + ", got \"" + std::string(pattern_) + "\"", suggestion);
  }

  // A misspelt name gets the closest signal, written as the whole pattern would be.
  const Signal& signal(std::string_view name) const {
    if (const Signal* s = find_signal(name)) return *s;
    if (name.empty()) fail(std::string("a pattern ") + std::string(syntax));
    ClosestName closest(name);
    for (const Signal& s : signals()) closest.consider(s.name);
    const auto near = closest.best();
    const std::string place(pattern_.substr(0, pattern_.size() - name.size()));
    fail("a signal name or * (" + signal_names() + ")", near ? "\"" + place + *near + "\"" : "");
  }

  // "ws3", "ws3-6", "ws*", "veh2", …
  Places places(std::string_view text) const {
    Places p;
    if (text.starts_with("veh")) {
      p.scope = SignalScope::vehicle;
    } else if (!text.starts_with("ws")) {
      fail(std::string("a pattern ") + std::string(syntax));
    }
    text.remove_prefix(prefix(p.scope).size());
    const std::size_t count = place_count(m_, p.scope);
    const std::string noun = std::string(scope_name(p.scope)) + "s";
    const std::string name(prefix(p.scope));
    const std::string exists = noun + " " + name + "1 to " + name + std::to_string(count);
    if (text == "*") {
      p.last = count - 1;
      return p;
    }
    const std::size_t dash = text.find('-');
    const std::optional<std::size_t> first = number(text.substr(0, dash));
    const std::optional<std::size_t> last = dash == std::string_view::npos ? first : number(text.substr(dash + 1));
    if (!first || !last || *first == 0 || *last < *first) {
      fail(std::string("a pattern ") + std::string(syntax) + " (N ≤ M, numbered from 1)");
    }
    if (*last > count) fail("one of the train's " + exists);
    p.first = *first - 1;
    p.last = *last - 1;
    return p;
  }

  static std::optional<std::size_t> number(std::string_view text) {
    std::size_t n = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return n;
  }

  // Signal `s` at places `p`: a wheelset signal at vehicles means at their wheelsets.
  void mark_at(const Signal& s, const Places& p) {
    if (s.scope == p.scope) {
      mark(s, p.first, p.last);
    } else if (s.scope == SignalScope::wheelset) {
      const VehicleModel& last = m_.vehicles[p.last];
      mark(s, m_.vehicles[p.first].first_wheelset, last.first_wheelset + last.wheelset_count - 1);
    }
  }

  void mark(const Signal& s, std::size_t first, std::size_t last) {
    std::vector<bool>& c = chosen_[static_cast<std::size_t>(&s - signals().data())];
    for (std::size_t place = first; place <= last; ++place) c[place] = true;
  }

  const Model& m_;
  const std::string& path_;
  std::vector<std::vector<bool>> chosen_;  // per signal of the table, per place
  std::size_t index_ = 0;
  std::string_view pattern_;
};

}  // namespace

// The signals of the valves as fitted (docs/wsp.md §2): in the default
// selection only where some vehicle has them, so that a train without them
// records what it always did.
constexpr std::string_view valve_signals[] = {"wsp_valve", "cylinder_pressure", "reservoir_pressure"};

std::vector<Column> select_outputs(const Model& m, std::span<const std::string> patterns, const std::string& path) {
  Selector selector(m, path);
  if (patterns.empty()) {
    selector.add(0, "*");
    const bool fitted =
        std::any_of(m.vehicles.begin(), m.vehicles.end(), [](const VehicleModel& v) { return v.wsp.valves.enabled; });
    if (!fitted) {
      for (const std::string_view name : valve_signals) selector.drop(name);
    }
  }
  std::vector<ScenarioProblem> found;  // every pattern's problem, not just the first
  for (std::size_t i = 0; i < patterns.size(); ++i) {
    try {
      selector.add(i, patterns[i]);
    } catch (const ScenarioError& e) {
      found.insert(found.end(), e.problems().begin(), e.problems().end());
    }
  }
  if (!found.empty()) throw ScenarioError(std::move(found));
  return selector.columns();
}

}  // namespace labrador
