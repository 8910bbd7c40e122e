#include "simulation_binding.hpp"

#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "io/scenario_loader.hpp"
#include "python_wsp.hpp"
#include "result.hpp"
#include "simulation/signals.hpp"
#include "simulation/simulation.hpp"

namespace py = pybind11;

namespace labrador::python {
namespace {

// The scenario is owned here so that the Model the Simulation refers to lives
// as long as it; neither moves after construction (pybind11 holds it by pointer).
// With a Python WSP controller, the scenario's vehicles call it (python_wsp.hpp).
struct SteppedRun {
  SteppedRun(const io::LoadedScenario& s, py::object wsp_controller)
      : controller(std::move(wsp_controller)), scenario(controller.installed(s)), sim(scenario.model) {}
  SteppedRun(const SteppedRun&) = delete;
  SteppedRun& operator=(const SteppedRun&) = delete;

  PythonWspController controller;
  io::LoadedScenario scenario;
  Simulation sim;
};

// A read-only view of `count` values `stride` bytes apart from `first`, whose
// numpy base is the SteppedRun: it follows the run as it steps. State and
// outputs are sized once, so the memory never moves.
template <class T>
py::array live_view(const py::object& self, const T* first, std::size_t count, std::size_t stride) {
  py::array a(py::dtype::of<T>(), {static_cast<py::ssize_t>(count)}, {static_cast<py::ssize_t>(stride)},
              count == 0 ? nullptr : first, self);
  a.attr("flags").attr("writeable") = false;
  return a;
}

// Each supported view by name: what it is a view of, per wheelset or channel.
py::array state_view(const py::object& self, const std::string& name) {
  const SteppedRun& r = self.cast<const SteppedRun&>();
  const State& s = r.sim.state();
  const StepOutputs& o = r.sim.outputs();
  const std::size_t n = s.wheelsets.size();
  constexpr std::size_t ws = sizeof(WheelsetState);
  constexpr std::size_t wo = sizeof(WheelsetOutputs);
  if (name == "angular_speed") return live_view(self, &s.wheelsets[0].angular_speed, n, ws);
  if (name == "friction_torque") return live_view(self, &s.wheelsets[0].friction_torque, n, ws);
  if (name == "creepage") return live_view(self, &o.wheelsets[0].creepage, n, wo);
  if (name == "wheel_rail_force") return live_view(self, &o.wheelsets[0].wheel_rail_force, n, wo);
  if (name == "force_per_load") return live_view(self, &o.wheelsets[0].adhesion, n, wo);
  if (name == "adhesion") return live_view(self, o.adhesion_in.data(), n, sizeof(double));
  if (name == "wheel_load") return live_view(self, o.wheel_load.data(), n, sizeof(double));
  if (name == "wsp_slide") return live_view(self, o.wsp_slide.data(), n, sizeof(double));
  if (name == "friction_brake_demand") return live_view(self, o.friction_force_demand.data(), n, sizeof(double));
  if (name == "dynamic_brake_demand") return live_view(self, o.dynamic_force_demand.data(), n, sizeof(double));
  if (name == "wsp_releasing") return live_view(self, &s.wsp[0].releasing, s.wsp.size(), sizeof(WspState));
  if (name == "sanding_request") return live_view(self, &s.wsp[0].sanding_request, s.wsp.size(), sizeof(WspState));
  if (name == "sander_laying")
    return live_view(self, s.sanders.empty() ? nullptr : &s.sanders[0].laying, s.sanders.size(), sizeof(SanderState));
  throw py::key_error("no state view named '" + name + "'");
}

// Any recorded signal (signals.hpp) now, by its column name's signal part:
// a float for a train signal, else an array per vehicle or wheelset.
py::object signal_now(const SteppedRun& r, const std::string& name) {
  const Signal* sig = find_signal(name);
  if (sig == nullptr) throw py::key_error("no signal named '" + name + "' (see labrador params or Result.signals)");
  const Model& m = r.sim.model();
  const State& s = r.sim.state();
  const StepOutputs& o = r.sim.outputs();
  if (sig->scope == SignalScope::train) return py::float_(sig->value(m, s, o, 0));
  const std::size_t n = sig->scope == SignalScope::vehicle ? m.vehicles.size() : m.wheelsets.size();
  py::array_t<double> a(static_cast<py::ssize_t>(n));
  for (std::size_t i = 0; i < n; ++i) a.mutable_at(i) = sig->value(m, s, o, i);
  return a;
}

// None: no override anywhere; a scalar: the same override for every item;
// else one value (or None) per item.
template <class T>
void set_overrides(std::vector<std::optional<T>>& slots, const py::object& values, const char* what) {
  if (values.is_none()) {
    std::ranges::fill(slots, std::nullopt);
    return;
  }
  if (!py::isinstance<py::sequence>(values) || py::isinstance<py::str>(values)) {
    std::ranges::fill(slots, values.cast<T>());
    return;
  }
  const auto seq = values.cast<py::sequence>();
  if (seq.size() != slots.size()) {
    throw py::value_error(std::string(what) + ": " + std::to_string(seq.size()) + " values given, expected " +
                          std::to_string(slots.size()) + " (one per item), a single value or None");
  }
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const py::object v = seq[i];
    slots[i] = v.is_none() ? std::nullopt : std::optional<T>(v.cast<T>());
  }
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<SteppedRun>(m, "Simulation", "A run stepped from Python: see labrador.Simulation")
      .def(py::init<const io::LoadedScenario&, py::object>(), py::arg("scenario"),
           py::arg("wsp_controller") = py::none())
      .def(
          "step",
          [](SteppedRun& r) {
            const bool more = r.sim.step();
            r.controller.raise_if_failed(r.sim.progress());
            return more;
          },
          "Advances one time step; False once the run has ended (standstill, a limit, non-finite)")
      .def(
          "run_until",
          [](SteppedRun& r, double t, double x) {
            {
              const py::gil_scoped_release no_gil;
              r.sim.run_until(t, x);
            }
            r.controller.raise_if_failed(r.sim.progress());
            return !r.sim.finished();
          },
          py::arg("t") = std::numeric_limits<double>::infinity(),
          py::arg("x") = std::numeric_limits<double>::infinity(),
          "Steps in C++, without the GIL, until time ≥ t [s] or position ≥ x [m] or the end; False once ended")
      .def(
          "cancel", [](SteppedRun& r) { r.sim.cancel(); }, "Ends the run here (end reason 'cancelled')")
      .def_property_readonly("finished", [](const SteppedRun& r) { return r.sim.finished(); })
      .def_property_readonly(
          "end", [](const SteppedRun& r) { return std::string(end_reason_name(r.sim.progress().reason)); },
          "The end reason; 'cancelled' while the run goes on")
      .def_property_readonly(
          "time", [](const SteppedRun& r) { return r.sim.state().time; }, "t [s]")
      .def_property_readonly(
          "position", [](const SteppedRun& r) { return r.sim.state().position; }, "x of the leading wheelset [m]")
      .def_property_readonly(
          "speed", [](const SteppedRun& r) { return r.sim.state().speed; }, "Train speed ẋ [m/s]")
      .def_property_readonly(
          "acceleration", [](const SteppedRun& r) { return r.sim.state().acceleration; }, "ẍ of the last step [m/s²]")
      .def_property_readonly("step_count", [](const SteppedRun& r) { return r.sim.state().step_count; })
      .def_property_readonly(
          "brake_demand", [](const SteppedRun& r) { return r.sim.outputs().brake_demand; },
          "The brake demand the last step used, the override included [m/s²]")
      .def_property_readonly(
          "time_step", [](const SteppedRun& r) { return r.sim.model().time_step; }, "Δt [s]")
      .def_property_readonly(
          "wheel_radius",
          [](const SteppedRun& r) {
            std::vector<double> radius;
            for (const WheelsetModel& w : r.sim.model().wheelsets) radius.push_back(w.wheel.radius);
            return radius;
          },
          "R of each wheelset [m]")
      .def_property_readonly(
          "wsp_channel",
          [](const SteppedRun& r) {
            std::vector<std::size_t> channel;
            for (const WheelsetModel& w : r.sim.model().wheelsets) channel.push_back(w.wsp_channel);
            return channel;
          },
          "Each wheelset's WSP channel (0-based index into wsp_releasing)")
      .def_property_readonly(
          "sander_wheelset",
          [](const SteppedRun& r) {
            std::vector<std::size_t> wheelset;
            for (const SanderModel& s : r.sim.model().sanders) wheelset.push_back(s.wheelset);
            return wheelset;
          },
          "The (0-based) wheelset of each fitted sander, in the order of set_sanding_request")
      .def("_view", &state_view, py::arg("name"))
      .def("signal", &signal_now, py::arg("name"),
           "A recorded signal's value now, e.g. 'speed' (float) or 'creepage' (array per wheelset)")
      .def(
          "set_brake_demand", [](SteppedRun& r, std::optional<double> demand) { r.sim.inputs().brake_demand = demand; },
          py::arg("demand"),
          "Replaces the driver's brake demand [m/s²] from the next step; None: the scenario's (§3.5)")
      .def(
          "set_friction_brake_demand",
          [](SteppedRun& r, const py::object& v) {
            set_overrides(r.sim.inputs().friction_force_demand, v, "friction_brake_demand");
          },
          py::arg("force"),
          "Per wheelset friction brake force at the rail [N] in place of the blended demand (§3.8); it still passes "
          "the "
          "dead time and lags (§2.7). A number for all, a sequence per wheelset, None for the built-in")
      .def(
          "set_wsp_release",
          [](SteppedRun& r, const py::object& v) { set_overrides(r.sim.inputs().wsp_release, v, "wsp_release"); },
          py::arg("release"),
          "Per wheelset: True releases its friction brake at the cylinder, False applies it, None leaves its WSP "
          "channel in charge (§2.7). A bool for all or a sequence per wheelset")
      .def(
          "set_sanding_request",
          [](SteppedRun& r, const py::object& v) {
            set_overrides(r.sim.inputs().sanding_request, v, "sanding_request");
          },
          py::arg("request"),
          "Per fitted sander (sander_wheelset order): request sand (True) or not (False) in place of the WSP's "
          "request (§2.8); None for the built-in")
      .def(
          "result", [](const SteppedRun& r) { return make_result(r.scenario, r.sim.progress()); },
          "The run so far as a Result (a copy: the run may go on)");
}

}  // namespace labrador::python
