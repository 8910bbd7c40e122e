"""labrador — passenger-train braking under low wheel–rail adhesion, from Python.

    import labrador
    result = labrador.run("scenarios/library/class158-leaf-patch.toml")
    result.summary.stopping_distance_m
    result.timeseries["speed"]        # numpy view of the recorded series
    result.to_pandas()                # a DataFrame, units in .attrs["units"]

A scenario is a TOML file (or JSON, for a name ending in .json), TOML text, a
dict in the JSON form, the name of a built-in scenario (library()), a
Scenario from load(), or None for the built-in default. See docs/python.md.
"""

import copy
import json
import os

from . import _labrador as _core
from ._labrador import Result, Scenario, ScenarioError

__all__ = ["Result", "Scenario", "ScenarioError", "Summary", "load", "run", "run_many", "params", "presets",
           "library"]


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
        elif scenario in library():
            loaded = _core.load_library(scenario)
        else:
            loaded = _core.load_text(scenario, "<string>")
    else:
        raise TypeError(f"a scenario is a path, TOML text, a dict, a library name or a Scenario, not {type(scenario).__name__}")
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


def params():
    """Every scenario parameter, as `labrador params --json` lists it: dicts of
    key, kind, unit, default, meaning and source."""
    return json.loads(_core.parameter_reference_json())


def presets():
    """The train presets a scenario can name (train.preset)."""
    return _core.presets()


def library():
    """The built-in scenarios, by name ("default", "library/t1107-none", …): run(name) runs one."""
    return _core.library()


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
