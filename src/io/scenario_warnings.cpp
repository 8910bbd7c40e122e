#include "io/scenario_warnings.hpp"

#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "driver/brake_controller.hpp"
#include "environment/adhesion_condition.hpp"
#include "io/document_reader.hpp"

namespace labrador::io {
namespace {

constexpr double mph = 0.44704;  // m/s, exact (international mile per hour)

class Warnings {
 public:
  explicit Warnings(const Node& root) : root_(root) {}

  void add(const std::string& key, std::string why) {
    InputProblem p = problem_at(locate(root_, key), root_, key, "");
    p.problem = std::move(why);
    p.warning = true;
    found.push_back(std::move(p));
  }
  [[nodiscard]] const Node* node(const std::string& key) const {
    const Node* n = locate(root_, key);
    return n != &root_ && n->kind != Node::Kind::table && n->kind != Node::Kind::array ? n : nullptr;
  }

  std::vector<InputProblem> found;

 private:
  const Node& root_;
};

// "75" where "75 mph" was meant: only a bare number, and only above what the train can run.
void bare_initial_speed(const Scenario& sc, Warnings& w) {
  const std::string key = "environment.initial_speed";
  const Node* n = w.node(key);
  if (!n || (n->kind != Node::Kind::integer && n->kind != Node::Kind::floating)) return;
  const double v = sc.environment.initial_speed;
  const double top = train_top_speed(sc.train);
  if (v <= top) return;
  w.add(key, fmt::format("a bare number is a speed in m/s: {:g} m/s is {:.0f} mph, above the train's top speed of "
                         "{:.0f} mph; if {:g} mph or {:g} km/h was meant, write \"{:g} mph\" or \"{:g} km/h\"",
                         v, v / mph, top / mph, v, v, v, v));
}

// §3.5: no controller position asks for more than the emergency rate.
void demand_above_emergency(const Scenario& sc, Warnings& w) {
  const double emergency = sc.brake_controller.emergency;
  const auto check = [&](const std::string& key, const std::string& text) {
    const double demand = brake_demand_from_text(sc.brake_controller, text);
    if (demand <= emergency * (1.0 + 1e-12)) return;
    const auto percent_g = [](double a) { return a / standard_gravity * 100.0; };
    w.add(key, fmt::format("a demand of {:.3g} m/s² ({:.3g} %g) is above the emergency rate of the brake controller, "
                           "{:.3g} m/s² ({:.3g} %g, brake_controller.emergency): a train's brakes are designed to give "
                           "at most that",
                           demand, percent_g(demand), emergency, percent_g(emergency)));
  };
  const BrakeDemandParams& d = sc.environment.brake_demand;
  check("environment.brake_demand.demand", d.demand);
  for (std::size_t i = 0; i < d.schedule.size(); ++i) {
    check("environment.brake_demand.schedule[" + std::to_string(i) + "].demand", d.schedule[i].demand);
  }
}

// §3.3: the built-in dry rail already has the highest μ0 measured on clean rail.
void mu0_above_dry(const Scenario& sc, Warnings& w) {
  const double dry = find_builtin_adhesion_condition("dry")->mu0;
  const auto check = [&](const std::string& key, double mu0) {
    if (mu0 <= dry) return;
    w.add(key, fmt::format("μ0 = {:g} is above the dry rail's {:g} (Polach's recommendation, docs/sources.md §2.2), "
                           "which already gives the 0.4-0.5 peak adhesion of clean dry rail",
                           mu0, dry));
  };
  for (std::size_t i = 0; i < sc.adhesion_conditions.size(); ++i) {
    check("adhesion_conditions[" + std::to_string(i) + "].mu0", sc.adhesion_conditions[i].condition.mu0);
  }
  for (std::size_t i = 0; i < sc.environment.adhesion.size(); ++i) {
    if (const auto mu0 = sc.environment.adhesion[i].mu0)
      check("environment.adhesion[" + std::to_string(i) + "].mu0", *mu0);
  }
}

// §2.7: a WSP timer shorter than the step cannot be resolved (the controller acts once a step).
void step_coarser_than_wsp(const Scenario& sc, Warnings& w) {
  const double dt = sc.simulation.time_step;
  double shortest = dt;
  std::string timer;
  for (std::size_t i = 0; i < sc.train.vehicles.size(); ++i) {
    const WspParams& p = sc.train.vehicles[i].wsp;
    if (!p.enabled) continue;
    for (const auto& [name, t] :
         {std::pair{"sample_period", p.sample_period}, std::pair{"release_time", p.release_time},
          std::pair{"reapply_time", p.reapply_time}}) {
      if (t > 0.0 && t < shortest) {
        shortest = t;
        timer = "train.vehicles[" + std::to_string(i) + "].wsp." + name;
      }
    }
  }
  if (timer.empty()) return;
  w.add("simulation.time_step",
        fmt::format("a time step of {:g} s is longer than the WSP's {} of {:g} s: the controller acts once a step, so "
                    "its timers run in whole steps and its cycles come later and fewer than the timer says",
                    dt, timer, shortest));
}

}  // namespace

double train_top_speed(const TrainParams& train) {
  double top = 0.0;
  for (const VehicleParams& v : train.vehicles) {
    if (v.dynamic_brake.enabled) top = std::max(top, v.dynamic_brake.top_speed);
  }
  return top > 0.0 ? top : 125.0 * mph;
}

std::vector<InputProblem> scenario_warnings(const Node& root, const Scenario& sc) {
  Warnings w(root);
  bare_initial_speed(sc, w);
  demand_above_emergency(sc, w);
  mu0_above_dry(sc, w);
  step_coarser_than_wsp(sc, w);
  return std::move(w.found);
}

}  // namespace labrador::io
