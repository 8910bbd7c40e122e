# Type stubs for the labrador package (docs/python.md): the public API of
# __init__.py and the compiled classes it re-exports from _labrador.
import os
from typing import Any, Iterable, Optional, Union

import numpy as np
import numpy.typing as npt
import pandas

ScenarioLike = Union[str, os.PathLike[str], dict[str, Any], "Scenario", None]

class ScenarioError(ValueError):
    """A scenario that cannot be read or compiled; str() is the CLI's message."""
    problems: list[dict[str, Any]]  # file, line, column, key, value, problem, expected, message

class Scenario:
    """A scenario read, checked and compiled."""
    @property
    def source(self) -> str: ...
    def resolved_toml(self) -> str: ...
    def resolved_json(self) -> str: ...

class Summary:
    """summary.json as attributes: .stopping_distance_m, .energy_J.drag, .wheelsets[0].max_creepage, …"""
    def __getattr__(self, name: str) -> Any: ...
    def to_dict(self) -> dict[str, Any]: ...

class Result:
    """One run: summary, events and the recorded time series."""
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def summary(self) -> Summary: ...
    @property
    def summary_dict(self) -> dict[str, Any]: ...
    @property
    def events(self) -> list[dict[str, Any]]: ...  # time, position, event, subject, number, vehicle
    @property
    def signals(self) -> list[dict[str, str]]: ...  # name, unit, meaning; time first
    @property
    def samples(self) -> npt.NDArray[np.float64]: ...  # rows × signals, read-only view
    @property
    def timeseries(self) -> dict[str, npt.NDArray[np.float64]]: ...  # read-only views of .samples
    def to_pandas(self) -> pandas.DataFrame: ...

def load(scenario: ScenarioLike = None, outputs: Optional[Iterable[str]] = None) -> Scenario: ...
def run(scenario: ScenarioLike = None, outputs: Optional[Iterable[str]] = None) -> Result: ...
def run_many(scenarios: Iterable[ScenarioLike], threads: Optional[int] = None,
             outputs: Optional[Iterable[str]] = None) -> list[Result]: ...
def params() -> list[dict[str, str]]: ...
def presets() -> list[str]: ...
def library() -> list[str]: ...
