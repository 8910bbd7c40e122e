#include "result.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "io/scenario_loader.hpp"
#include "io/summary_json.hpp"
#include "json_to_python.hpp"
#include "simulation/signals.hpp"

namespace py = pybind11;

namespace labrador::python {
namespace {

std::vector<double> contiguous_rows(const Recorder& rec) {
  const std::size_t width = 1 + rec.columns().size();
  std::vector<double> out(rec.rows() * width);
  for (std::size_t r = 0; r < rec.rows(); ++r)
    std::ranges::copy(rec.row(r), out.begin() + static_cast<std::ptrdiff_t>(r * width));
  return out;
}

std::size_t width(const Result& r) { return 1 + r.columns.size(); }

// A read-only view of `r`'s samples with the Result `self` as its base.
py::array view(const py::object& self, const Result& r, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides, std::size_t first_column) {
  py::array a(py::dtype::of<double>(), std::move(shape), std::move(strides), r.samples.data() + first_column, self);
  a.attr("flags").attr("writeable") = false;
  return a;
}

py::array column(const py::object& self, std::size_t c) {
  const Result& r = self.cast<const Result&>();
  const auto stride = static_cast<py::ssize_t>(width(r) * sizeof(double));
  return view(self, r, {static_cast<py::ssize_t>(r.rows)}, {stride}, c);
}

py::dict signal(std::string_view name, std::string_view unit, std::string_view meaning) {
  py::dict d;
  d["name"] = name;
  d["unit"] = unit;
  d["meaning"] = meaning;
  return d;
}

// As events.csv writes them (io/events_csv.hpp): numbers 1-based.
py::list event_list(const Result& r) {
  py::list list;
  for (const RunEvent& e : r.events) {
    py::dict d;
    d["time"] = e.time;
    d["position"] = e.position;
    d["event"] = event_name(e.kind);
    d["subject"] = subject_name(event_subject(e.kind));
    d["number"] = e.index + 1;
    d["vehicle"] = e.vehicle + 1;
    list.append(std::move(d));
  }
  return list;
}

// A Result's fields as Python values: a column by its name, signal and
// place; an event's kind by its number; the samples as bytes.
py::tuple result_state(const Result& r) {
  py::list columns;
  for (const Column& c : r.columns) columns.append(py::make_tuple(c.name, c.signal->name, c.index));
  py::list events;
  for (const RunEvent& e : r.events)
    events.append(py::make_tuple(e.time, e.position, static_cast<int>(e.kind), e.index, e.vehicle));
  const py::bytes samples(reinterpret_cast<const char*>(r.samples.data()), r.samples.size() * sizeof(double));
  return py::make_tuple(r.name, r.source, static_cast<int>(r.end), r.stopping_distance, r.summary.dump(), events,
                        columns, r.rows, samples);
}

Result result_from_state(const py::tuple& t) {
  if (t.size() != 9) throw std::runtime_error("not a pickled labrador.Result");
  Result r;
  r.name = t[0].cast<std::string>();
  r.source = t[1].cast<std::string>();
  r.end = static_cast<EndReason>(t[2].cast<int>());
  r.stopping_distance = t[3].cast<double>();
  r.summary = nlohmann::json::parse(t[4].cast<std::string>());
  for (const py::handle e : t[5].cast<py::list>()) {
    const auto f = e.cast<py::tuple>();
    r.events.push_back({f[0].cast<double>(), f[1].cast<double>(), static_cast<EventKind>(f[2].cast<int>()),
                        f[3].cast<std::size_t>(), f[4].cast<std::size_t>()});
  }
  for (const py::handle c : t[6].cast<py::list>()) {
    const auto f = c.cast<py::tuple>();
    const Signal* signal = find_signal(f[1].cast<std::string>());
    if (signal == nullptr) throw std::runtime_error("a pickled labrador.Result of an unknown signal");
    r.columns.push_back({f[0].cast<std::string>(), signal, f[2].cast<std::size_t>()});
  }
  r.rows = t[7].cast<std::size_t>();
  const std::string bytes = t[8].cast<std::string>();
  if (bytes.size() != r.rows * width(r) * sizeof(double))
    throw std::runtime_error("a pickled labrador.Result cut short");
  r.samples.resize(r.rows * width(r));
  std::memcpy(r.samples.data(), bytes.data(), bytes.size());
  return r;
}

}  // namespace

Result run_scenario(const io::LoadedScenario& s) { return make_result(s, run(s.model)); }

Result make_result(const io::LoadedScenario& s, const RunResult& run_result) {
  Result r;
  r.name = s.scenario.name;
  r.source = s.source;
  RunSummary summary = summarise(s.model, run_result);
  summary.warnings = io::warning_summaries(s);  // as the CLI's summary.json
  r.end = summary.end;
  r.stopping_distance = summary.stopping_distance;
  r.summary = io::summary_json(summary);
  r.events = run_result.events;
  const Recorder& rec = *run_result.recording;
  r.columns = rec.columns();
  r.rows = rec.rows();
  r.samples = contiguous_rows(rec);
  return r;
}

void bind_result(py::module_& m) {
  py::class_<Result>(m, "Result", "One run: its summary, events and recorded time series")
      .def_readonly("name", &Result::name, "The scenario's name")
      .def_readonly("source", &Result::source, "Where the scenario was read from")
      .def_property_readonly(
          "summary_dict", [](const Result& r) { return to_python(r.summary); },
          "The summary as a dict: summary.json without its scenario and source")
      .def_property_readonly("events", &event_list,
                             "The events in time order, as events.csv: time [s], position [m], event, subject, number, "
                             "vehicle (numbers 1-based)")
      .def_property_readonly(
          "signals",
          [](const Result& r) {
            py::list list;
            list.append(signal("time", "s", "Simulation time"));
            for (const Column& c : r.columns) list.append(signal(c.name, c.signal->unit, c.signal->meaning));
            return list;
          },
          "The recorded columns, time first: name (as in timeseries.csv), unit, meaning")
      .def_property_readonly(
          "samples",
          [](const py::object& self) {
            const Result& r = self.cast<const Result&>();
            const auto w = static_cast<py::ssize_t>(width(r));
            return view(self, r, {static_cast<py::ssize_t>(r.rows), w},
                        {w * py::ssize_t{sizeof(double)}, sizeof(double)}, 0);
          },
          "The whole time series, rows × signals (time first), read-only, without a copy")
      .def_property_readonly(
          "timeseries",
          [](const py::object& self) {
            const Result& r = self.cast<const Result&>();
            py::dict d;
            d["time"] = column(self, 0);
            for (std::size_t c = 0; c < r.columns.size(); ++c) d[py::str(r.columns[c].name)] = column(self, c + 1);
            return d;
          },
          "Each signal by name, time included: read-only strided views of .samples, without a copy")
      .def("__repr__",
           [](const Result& r) {
             return "<labrador.Result " + r.name + ": " + end_reason_name(r.end) + " after " +
                    std::to_string(r.stopping_distance) + " m, " + std::to_string(r.rows) + " samples of " +
                    std::to_string(width(r)) + " signals>";
           })
      .def(py::pickle(&result_state, &result_from_state));
}

}  // namespace labrador::python
