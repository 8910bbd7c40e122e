// simulation/scenario.hpp — a scenario: everything a run needs, in SI.
//
// A Scenario is the user-facing description after unit conversion and the
// train's set-up (preset, units, overrides: io/scenario_spec.hpp), before
// validation and compilation into a Model (simulation/compile.hpp). Its
// visit() is the root of the parameter list.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/fields.hpp"
#include "core/ranges.hpp"
#include "driver/brake_controller.hpp"
#include "environment/environment.hpp"
#include "train/train.hpp"

namespace labrador {

// How `labrador run` writes the time series (io/csv_writer, io/hdf5_writer).
enum class OutputFormat { csv, hdf5 };

inline constexpr Choice<OutputFormat> output_format_choices[] = {
    {"csv", OutputFormat::csv, "timeseries.csv: text, a column per signal"},
    {"hdf5", OutputFormat::hdf5, "timeseries.h5: a dataset per signal, with the summary and the resolved scenario"},
};

// How the wheel's backward-Euler equation is solved (docs/model.md §Numerics):
// `reference` as every release before `numerics` existed did, to the last
// bit; `fast`, the default, whatever the accuracy guard admits that is faster
// (wheelset/wheel.hpp; today the same as `reference`).
enum class Numerics { fast, reference };

inline constexpr Choice<Numerics> numerics_choices[] = {
    {"fast", Numerics::fast,
     "the default: the fastest numerics within the accuracy guard of docs/model.md §Numerics (in this release "
     "the same as reference)"},
    {"reference", Numerics::reference, "stops at 1e-4: the figures of the releases before `numerics`, to the last bit"},
};

struct SimulationParams {
  double time_step = 5e-3;           // [s]; justified by the convergence study (docs/model.md §numerics)
  double output_interval = 0.05;     // time-series sample interval [s] (20 Hz)
  double time_limit = 600.0;         // a run ends here if not stopped [s]
  double distance_limit = 20000.0;   // a run ends after this distance if not stopped [m]
  double slide_creepage = 0.10;      // creepage above which a wheelset counts as sliding in the summary [1]
  std::vector<std::string> outputs;  // time-series signals to record, as patterns (empty: all)
  OutputFormat format = OutputFormat::csv;
  Numerics numerics = Numerics::fast;
};

template <class V>
void visit(V& v, SimulationParams& p) {
  v.quantity(p.time_step,
             {"time_step", Dimension::time, "Integration time step", "convergence study, docs/model.md §numerics"},
             between(1e-6, 0.1, "converged at 5 ms; 1 µs resolves anything, 0.1 s misses the brake dynamics"));
  v.quantity(p.output_interval, {"output_interval", Dimension::time, "Interval between time-series samples", "user"},
             between(1e-6, 60.0, "at least the smallest time step; a minute samples a stop"));
  v.quantity(p.time_limit, {"time_limit", Dimension::time, "End the run after this time if not at standstill", "user"},
             above(0.0, max_run_time, run_time_reason));
  v.quantity(p.distance_limit,
             {"distance_limit", Dimension::length, "End the run after this distance if not at standstill", "user"},
             above(0.0, 2e6, "2000 km; even a stop from 150 m/s at 0.01 m/s² is over in 1125 km"));
  v.quantity(p.slide_creepage,
             {"slide_creepage", Dimension::dimensionless, "Creepage above which a wheelset counts as sliding (summary)",
              "choice, docs/model.md"},
             slide_ratio);
  v.text_list(p.outputs, {"outputs", Dimension::dimensionless,
                          "Time-series signals to record: speed, creepage (every wheelset), ws1.creepage, "
                          "ws3-6.adhesion, ws*.creepage, veh2.*, * (empty: all; see below)",
                          "paper §5"});
  v.choice(p.format,
           {"format", Dimension::dimensionless, "File format of the time series (`labrador run --format`)", "user"},
           std::span<const Choice<OutputFormat>>(output_format_choices));
  v.choice(p.numerics,
           {"numerics", Dimension::dimensionless, "How the wheel's backward-Euler equation is solved",
            "choice, docs/model.md §Numerics (the accuracy guard)"},
           std::span<const Choice<Numerics>>(numerics_choices));
  v.check(p.output_interval >= p.time_step, "output_interval", "output_interval ≥ time_step");
}

// Which set of model choices the `model` defaults of the scenario take
// (conditioning.law and .recovery, sander.control): the best-evidenced laws,
// or exactly the paper's (docs/model.md §Model choices).
enum class ModelSet { evidence, paper };

inline constexpr Choice<ModelSet> model_set_choices[] = {
    {"evidence", ModelSet::evidence,
     "sand on the rail head (sand_layer), recovery by dissipated energy, GM/RT2461 sander control"},
    {"paper", ModelSet::paper, "the paper's laws: Lawton's sand law (sand_only), no recovery, §3.7 control (wsp)"},
};

struct Scenario {
  std::string name = "unnamed scenario";
  ModelSet model = ModelSet::evidence;
  TrainParams train;
  EnvironmentParams environment;
  BrakeControllerParams brake_controller;
  std::vector<NamedConditionParams> adhesion_conditions;
  SimulationParams simulation;
};

// The scenario's keys, with `train` read into `train`: the Scenario's own
// TrainParams, or (io/scenario_spec.hpp) the train set-up it is built from.
template <class V, class Train>
void visit_scenario(V& v, Scenario& s, Train& train) {
  v.text(s.name, {"name", Dimension::dimensionless, "Title of the scenario", "user"});
  v.choice(s.model,
           {"model", Dimension::dimensionless,
            "Model choices that the `model` defaults take (conditioning.law, .recovery, sander.control)",
            "docs/model.md §Model choices"},
           std::span<const Choice<ModelSet>>(model_set_choices));
  v.table(train, {"train", Dimension::dimensionless, "Train module", "paper §2.2"});
  v.table(s.environment, {"environment", Dimension::dimensionless, "Environment layer", "paper §2.1"});
  v.table(s.brake_controller,
          {"brake_controller", Dimension::dimensionless, "Driver's brake controller", "paper §3.5"});
  v.table_list(s.adhesion_conditions, {"adhesion_conditions", Dimension::dimensionless,
                                       "User-defined adhesion conditions (Polach parameter sets)", "paper §3.3"});
  v.table(s.simulation, {"simulation", Dimension::dimensionless, "Time step, outputs and stop conditions", "labrador"});
}

template <class V>
void visit(V& v, Scenario& s) {
  visit_scenario(v, s, s.train);
}

}  // namespace labrador
