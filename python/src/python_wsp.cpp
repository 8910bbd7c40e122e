#include "python_wsp.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <pybind11/stl.h>

namespace py = pybind11;

namespace labrador::python {
namespace {

// One channel's view of the controller, as the ABI's create() makes it.
struct PythonChannel {
  PythonWspController* owner = nullptr;
  labrador_wsp_channel_info info{};
};

// What the callable is given: the ABI's sample with the channel it is of.
struct PythonWspSample {
  labrador_wsp_sample in;
  labrador_wsp_channel_info channel;
};

py::tuple per_wheelset(const PythonWspSample& s, const double* values) {
  py::tuple t(s.in.wheelset_count);
  for (std::uint32_t k = 0; k < s.in.wheelset_count; ++k) t[k] = values[k];
  return t;
}

// The options text carries the controller's address: create() is called
// while the Simulation is made, with the PythonWspController alive.
void* python_create(const labrador_wsp_channel_info* channel, char* error, std::size_t error_size) {
  auto* owner = reinterpret_cast<PythonWspController*>(std::strtoull(channel->options, nullptr, 16));
  if (owner == nullptr) {
    std::snprintf(error, error_size, "no Python controller");
    return nullptr;
  }
  auto* c = new PythonChannel{owner, *channel};
  c->info.options = "";
  return c;
}

void python_destroy(void* state) { delete static_cast<PythonChannel*>(state); }

int python_sample(void* state, const labrador_wsp_sample* in, labrador_wsp_output* out, char* error,
                  std::size_t error_size) {
  auto* c = static_cast<PythonChannel*>(state);
  const py::gil_scoped_acquire gil;
  try {
    const py::object command = c->owner->callable(PythonWspSample{*in, c->info});
    if (py::isinstance<py::str>(command)) {
      const std::string name = command.cast<std::string>();
      if (name == "apply" || name == "hold" || name == "dump") {
        out->command = name == "apply" ? LABRADOR_WSP_APPLY : name == "hold" ? LABRADOR_WSP_HOLD : LABRADOR_WSP_DUMP;
        return 0;
      }
    } else if (py::isinstance<py::int_>(command) && !py::isinstance<py::bool_>(command)) {
      out->command = command.cast<std::int32_t>();  // checked by wsp_plugin_sample
      return 0;
    }
    const std::string shown = py::repr(command).cast<std::string>();
    std::snprintf(error, error_size, "returned %.200s, expected \"apply\", \"hold\" or \"dump\" (or 0, 1, 2)",
                  shown.c_str());
    return 1;
  } catch (py::error_already_set& e) {
    if (!c->owner->raised) c->owner->raised = std::current_exception();
    std::snprintf(error, error_size, "raised %.300s", e.what());
    return 1;
  }
}

constexpr labrador_wsp_controller python_table = {LABRADOR_WSP_ABI_VERSION, "Python controller", python_create,
                                                  python_destroy, python_sample};

}  // namespace

PythonWspController::PythonWspController(py::object c) : callable(std::move(c)) {
  if (callable.is_none()) return;
  if (!PyCallable_Check(callable.ptr())) throw py::type_error("wsp_controller: a callable(sample) -> command");
  plugin_ = std::make_shared<WspPlugin>();
  plugin_->name = "Python controller";
  plugin_->path = py::repr(callable).cast<std::string>();
  plugin_->table = &python_table;
}

io::LoadedScenario PythonWspController::installed(const io::LoadedScenario& s) const {
  io::LoadedScenario copy = s;
  if (!plugin_) return copy;
  char address[32];
  std::snprintf(address, sizeof address, "%jx", static_cast<std::uintmax_t>(reinterpret_cast<std::uintptr_t>(this)));
  for (VehicleModel& v : copy.model.vehicles) {
    v.wsp.enabled = true;
    v.wsp.controller = WspController::plugin;
    v.wsp.plugin_options = address;
    v.wsp_plugin = plugin_;
  }
  return copy;
}

void PythonWspController::raise_if_failed(const RunResult& r) {
  if (raised) {
    const std::exception_ptr e = raised;
    raised = nullptr;
    std::rethrow_exception(e);
  }
  if (r.reason == EndReason::cancelled && !r.failure.empty()) throw std::runtime_error(r.failure);
}

void bind_wsp_controller(py::module_& m) {
  py::class_<PythonWspSample>(m, "WspSample",
                              "One controller sample of a WSP channel, as a C plug-in's sample() gets it "
                              "(labrador/wsp_controller.h); SI units")
      .def_property_readonly(
          "channel", [](const PythonWspSample& s) { return s.channel.channel; }, "0-based, over the train")
      .def_property_readonly(
          "vehicle", [](const PythonWspSample& s) { return s.channel.vehicle; }, "0-based")
      .def_property_readonly(
          "sample_period", [](const PythonWspSample& s) { return s.channel.sample_period; }, "[s]")
      .def_property_readonly(
          "time", [](const PythonWspSample& s) { return s.in.time; }, "t [s]")
      .def_property_readonly(
          "reference_speed", [](const PythonWspSample& s) { return s.in.reference_speed; },
          "The WSP's train speed [m/s]")
      .def_property_readonly(
          "reference_acceleration", [](const PythonWspSample& s) { return s.in.reference_acceleration; }, "[m/s²]")
      .def_property_readonly(
          "brake_demand", [](const PythonWspSample& s) { return s.in.brake_demand; }, "The driver's demand [m/s²]")
      .def_property_readonly(
          "wheel_speed", [](const PythonWspSample& s) { return per_wheelset(s, s.in.wheel_speed); },
          "Per wheelset of the channel: ωR as measured [m/s]")
      .def_property_readonly(
          "wheel_acceleration", [](const PythonWspSample& s) { return per_wheelset(s, s.in.wheel_acceleration); },
          "Per wheelset: its change over the last sample period [m/s²]")
      .def_property_readonly(
          "friction_demand", [](const PythonWspSample& s) { return per_wheelset(s, s.in.friction_demand); },
          "Per wheelset: friction brake force demanded at the rail [N]");
}

}  // namespace labrador::python
