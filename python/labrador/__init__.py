"""labrador — passenger-train braking under low wheel–rail adhesion, from Python.

    import labrador
    result = labrador.run("class158-leaf-patch")   # or a file: "my-stop.toml"
    result.summary.stopping_distance_m
    result.timeseries["speed"]        # numpy view of the recorded series
    result.to_pandas()                # a DataFrame, units in .attrs["units"]

A scenario is a TOML file (or JSON, for a name ending in .json), TOML text, a
dict in the JSON form, the name of a built-in scenario (library(): the names
`labrador list` gives), a Scenario from load(), or None for the built-in
default. The warnings a scenario carries (unusual values, used as given) are
also issued as ScenarioWarning. See docs/python.md.
"""

import copy
import io
import json
import os
import warnings

from . import _labrador as _core
from ._labrador import Result, Scenario, ScenarioError, WspSample

__all__ = ["Result", "Scenario", "ScenarioError", "ScenarioWarning", "Simulation", "StudyResult", "Summary", "load", "run",
           "run_many", "study", "params", "presets", "library", "WspSample"]


class ScenarioWarning(UserWarning):
    """A value of a scenario that is possible but unusual, used as given: the
    warnings `labrador check` prints and summary.json lists. Filter them with
    warnings.simplefilter("ignore", labrador.ScenarioWarning)."""


def _library_name(name):
    """The name of a built-in scenario; a former one (its path,
    "library/class158-leaf-patch") is taken for a release, with a FutureWarning."""
    now = _core.renamed(name)
    if now is None:
        return name
    warnings.warn(f"'{name}' is now called '{now}', as labrador list names it; the old name will be refused in a "
                  "later release", FutureWarning, stacklevel=4)
    return now


def _looks_like_a_name(text):
    """One word, not TOML: a misspelt library name is answered as one, not as a TOML syntax error."""
    return "\n" not in text and "=" not in text and "[" not in text


def load(scenario=None, outputs=None):
    """Reads, checks and compiles a scenario; raises ScenarioError for bad input.

    outputs, if given, replaces simulation.outputs: the signal patterns to
    record (e.g. ["speed", "ws1.creepage"]; see `labrador params`).
    """
    if isinstance(scenario, Scenario):
        loaded = scenario
    elif scenario is None:
        loaded = _core.load_default()
    elif isinstance(scenario, dict):
        # json.dumps writes each float so that it reads back exactly.
        loaded = _core.load_json(json.dumps(scenario), "<dict>")
    elif isinstance(scenario, os.PathLike):
        loaded = _core.load_file(os.fspath(scenario))
    elif isinstance(scenario, str):
        if "\n" not in scenario and scenario.endswith((".toml", ".json")):
            loaded = _core.load_file(scenario)
        elif _looks_like_a_name(scenario):
            loaded = _core.load_library(_library_name(scenario))
        else:
            loaded = _core.load_text(scenario, "<string>")
    else:
        raise TypeError(f"a scenario is a path, TOML text, a dict, a library name or a Scenario, not {type(scenario).__name__}")
    if not isinstance(scenario, Scenario):
        for message in loaded.warnings:
            warnings.warn(message, ScenarioWarning, stacklevel=3)
    return loaded if outputs is None else _core.with_outputs(loaded, list(outputs))


def run(scenario=None, outputs=None):
    """Runs a scenario (anything load() reads) to its end and returns its Result.

    The run does not hold the GIL, so Python threads can run several at once.
    """
    return _core.run(load(scenario, outputs))


def run_many(scenarios, threads=None, outputs=None):
    """Runs every scenario on `threads` workers (default: every core), without
    the GIL; results in input order, identical to run() on each in turn."""
    loaded = [load(s, outputs) for s in scenarios]
    return _core.run_many(loaded, threads or 0)


def _table(text):
    """A CSV table of a study as a DataFrame, None for none. Numbers are read
    back exactly: the tables hold the shortest text that does, which pandas'
    default parser can miss by an ulp."""
    import pandas

    return None if text is None else pandas.read_csv(io.StringIO(text), float_precision="round_trip")


class StudyResult:
    """A study's results: .name; .runs, a DataFrame with a row per run (run
    number, varied keys, end reason, every summary measure: runs.csv);
    .statistics, per measure count, mean, standard deviation and percentiles
    (statistics.csv); .overrun, P(stopping distance > limit) with its Wilson
    interval as runs accumulate (overrun.csv), or None without overrun_limit."""

    def __init__(self, tables):
        self.name = tables.name
        self.runs = _table(tables.runs)
        self.statistics = _table(tables.statistics)
        self.overrun = _table(tables.overrun)

    def __repr__(self):
        return f"<labrador.StudyResult {self.name}: {len(self.runs)} runs>"


def study(study, threads=None, samples=None, seed=None):
    """Runs a study — grid, Monte Carlo or any kind `labrador study` runs — and
    returns a StudyResult (DataFrames; needs pandas). `study` is a study file
    (str ending in .toml, or a pathlib.Path), a built-in study by name
    ("studies/autumn-monte-carlo"), or TOML text. `samples` and `seed`
    replace the file's (Monte Carlo). Runs on `threads` workers (default:
    every core) without the GIL; the tables are those `labrador study` writes,
    bit-identical with any number of threads."""
    is_file = isinstance(study, os.PathLike) or ("\n" not in study and study.endswith(".toml"))
    return StudyResult(_core.study(os.fspath(study), is_file, threads or 0, samples, seed))


class CompareResult:
    """A compare study's results: .name; .runs, a DataFrame with a row per run
    (run, configuration, model_variant, draw, varied keys, every summary
    measure: runs.csv; draw k has the same varied values in every
    configuration and variant); .comparison, a row per configuration × model
    variant: stopping distance statistics, the paired difference from the
    baseline with its 95 % t interval, P(overrun) with its Wilson interval and
    its change with Newcombe's interval, the means of sand, WSP cycles, slide,
    longest lock and contact temperature (comparison.csv); .verdict, the
    ranking under each model variant and whether it is robust (verdict.txt)."""

    def __init__(self, tables):
        self.name = tables.name
        self.runs = _table(tables.runs)
        self.comparison = _table(tables.comparison)
        self.verdict = tables.verdict

    def __repr__(self):
        return f"<labrador.CompareResult {self.name}: {len(self.comparison)} configurations × variants>"


def compare(study, threads=None, samples=None, seed=None):
    """Runs a compare study (kind = "compare", docs/compare.md) as `labrador
    study` does and returns a CompareResult (DataFrames; needs pandas).
    `study` is a file, a built-in study by name
    ("studies/class158-autumn-sander-vs-wsp") or TOML text, as for study();
    `samples` and `seed` replace the file's (the number of draws). Every
    refusal of the study file comes before any run."""
    is_file = isinstance(study, os.PathLike) or ("\n" not in study and study.endswith(".toml"))
    tables = _core.study(os.fspath(study), is_file, threads or 0, samples, seed)
    if tables.comparison is None:
        raise ValueError("not a compare study (kind = \"compare\"): use labrador.study()")
    return CompareResult(tables)


def params():
    """Every scenario parameter, as `labrador params --json` lists it: dicts of
    key, kind, unit, default, meaning and source."""
    return json.loads(_core.parameter_reference_json())


def presets():
    """The train presets a scenario can name (train.preset)."""
    return _core.presets()


def library():
    """The built-in scenarios, by the names `labrador list` gives ("default", "t1107-none", …): run(name) runs one."""
    return _core.library()


class Simulation(_core.Simulation):
    """A run stepped from Python, for a controller written in Python.

        sim = labrador.Simulation("class158-low-adhesion-wsp")
        while sim.step():                     # one time step; False at the end
            if sim.creepage.max() > 0.1:      # live views of the state
                sim.set_wsp_release(True)     # inputs hold until changed
        result = sim.result()                 # a Result, as run() gives

    It runs the same step as run(): with no inputs set, its result equals
    run()'s bit for bit. `sim.run_until(t=…, x=…)` steps in C++ without the GIL.

    State, read between steps (floats): time, position, speed, acceleration,
    brake_demand, step_count, finished, end. Per wheelset, read-only numpy views
    that follow the run (no copy; the Simulation is their base): angular_speed
    [rad/s], creepage, adhesion (incoming μ0, sand included), force_per_load
    (utilised adhesion), wheel_load [N], wheel_rail_force [N], friction_torque
    [N·m], friction_brake_demand and dynamic_brake_demand [N], wsp_slide; per WSP
    channel: wsp_releasing, sanding_request; per sander: sander_laying.
    sim.signal(name) evaluates any recorded signal ('veh1.reference_speed' is
    sim.signal('reference_speed')[0]).

    Inputs, set between steps and held until changed (None: labrador's own):
    set_brake_demand(m/s² | None), set_friction_brake_demand(N | list | None),
    set_wsp_release(bool | list | None), set_sanding_request(bool | list | None).
    See docs/python.md "Step by step".

    wsp_controller, a callable(sample) -> "apply" | "hold" | "dump", is the WSP
    controller of every channel (every vehicle's WSP on), called at each
    controller sample with a WspSample: the fields a C plug-in gets
    (docs/wsp.md "Plug-in controllers"). An exception it raises ends the run
    and is raised by step() or run_until().
    """

    _views = ("angular_speed", "friction_torque", "creepage", "wheel_rail_force", "force_per_load", "adhesion",
              "wheel_load", "wsp_slide", "friction_brake_demand", "dynamic_brake_demand", "wsp_releasing",
              "sanding_request", "sander_laying")

    def __init__(self, scenario=None, outputs=None, wsp_controller=None):
        super().__init__(load(scenario, outputs), wsp_controller)
        # Made once: each is a live view, so reading one per step costs an attribute lookup.
        for name in self._views:
            setattr(self, name, self._view(name))


class Summary:
    """A run's summary (summary.json) with its fields as attributes:
    summary.stopping_distance_m, summary.energy_J.drag, summary.wheelsets[0].max_creepage.
    Indices (wheelset, vehicle, channel) are 1-based, as in every output."""

    __slots__ = ("_fields",)

    def __init__(self, fields):
        self._fields = fields

    def __getattr__(self, name):
        try:
            return _attributes(self._fields[name])
        except KeyError:
            raise AttributeError(name) from None

    def __dir__(self):
        return list(self._fields)

    def __eq__(self, other):
        return isinstance(other, Summary) and self._fields == other._fields

    def __repr__(self):
        return f"Summary({self._fields!r})"

    # __getattr__ would recurse on a Summary being unpickled (no _fields yet).
    def __reduce__(self):
        return Summary, (self._fields,)

    def to_dict(self):
        """The summary as a dict: json.load() of summary.json, less the
        scenario and source it adds (Result.name and Result.source)."""
        return copy.deepcopy(self._fields)


def _attributes(value):
    if isinstance(value, dict):
        return Summary(value)
    if isinstance(value, list):
        return [_attributes(v) for v in value]
    return value


def _summary(self):
    """The run's summary (Summary): stopping distance, decelerations, energy, WSP, sanding, per wheelset."""
    return Summary(self.summary_dict)


def _to_pandas(self):
    """The time series as a pandas DataFrame (a copy, so it can be edited),
    columns named as in timeseries.csv ("time", "speed", "ws1.creepage", …)
    and their units in df.attrs["units"]. Needs pandas."""
    import pandas

    names = [s["name"] for s in self.signals]
    frame = pandas.DataFrame(self.samples, columns=names, copy=True)
    frame.attrs["units"] = {s["name"]: s["unit"] for s in self.signals}
    return frame


# Added to the compiled class rather than wrapping it, so that a Result's
# arrays have the Result itself as their numpy base.
Result.summary = property(_summary)
Result.to_pandas = _to_pandas
