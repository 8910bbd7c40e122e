# Type stubs for the labrador package (docs/python.md): the public API of
# __init__.py and the compiled classes it re-exports from _labrador.
import os
from typing import Any, Callable, Iterable, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt
import pandas

ScenarioLike = Union[str, os.PathLike[str], dict[str, Any], "Scenario", None]

class ScenarioError(ValueError):
    """A scenario that cannot be read or compiled; str() is the CLI's message."""
    problems: list[dict[str, Any]]  # file, line, column, key, value, problem, expected, message

class ScenarioWarning(UserWarning):
    """An unusual value of a scenario, used as given; issued when a scenario is read."""

class Scenario:
    """A scenario read, checked and compiled."""
    @property
    def source(self) -> str: ...
    @property
    def warnings(self) -> list[str]: ...
    def resolved_toml(self) -> str: ...
    def resolved_json(self) -> str: ...

class Summary:
    """summary.json as attributes: .stopping_distance_m, .energy_J.drag, .wheelsets[0].max_creepage, …"""
    def __getattr__(self, name: str) -> Any: ...
    def to_dict(self) -> dict[str, Any]: ...

class Result:
    """One run: summary, events and the recorded time series; it pickles."""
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

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]

class WspSample:
    """One WSP controller sample of a channel (labrador/wsp_controller.h's fields); SI units."""
    channel: int  # 0-based
    vehicle: int  # 0-based
    sample_period: float  # [s]
    time: float  # [s]
    reference_speed: float  # [m/s]
    reference_acceleration: float  # [m/s²]
    brake_demand: float  # [m/s²]
    wheel_speed: Tuple[float, ...]  # per wheelset of the channel [m/s]
    wheel_acceleration: Tuple[float, ...]  # [m/s²]
    friction_demand: Tuple[float, ...]  # [N]

class Simulation:
    """A run stepped from Python; its result equals run()'s when no input is set."""
    def __init__(self, scenario: ScenarioLike = None, outputs: Optional[Iterable[str]] = None,
                 wsp_controller: Optional[Callable[["WspSample"], Union[str, int]]] = None) -> None: ...
    def step(self) -> bool: ...  # one time step; False once the run has ended
    def run_until(self, t: float = ..., x: float = ...) -> bool: ...  # C++ loop, without the GIL
    def cancel(self) -> None: ...
    def result(self) -> Result: ...  # the run so far (a copy)
    def signal(self, name: str) -> Union[float, FloatArray]: ...  # any recorded signal, now
    def set_brake_demand(self, demand: Optional[float]) -> None: ...  # [m/s²]; None: the scenario's
    def set_friction_brake_demand(self, force: Union[None, float, Sequence[Optional[float]]]) -> None: ...  # [N] per wheelset
    def set_wsp_release(self, release: Union[None, bool, Sequence[Optional[bool]]]) -> None: ...  # per wheelset
    def set_sanding_request(self, request: Union[None, bool, Sequence[Optional[bool]]]) -> None: ...  # per sander
    finished: bool
    end: str  # end reason; "cancelled" while running
    time: float  # [s]
    position: float  # [m]
    speed: float  # [m/s]
    acceleration: float  # [m/s²]
    brake_demand: float  # used by the last step [m/s²]
    step_count: int
    time_step: float  # [s]
    wheel_radius: list[float]  # [m]
    wsp_channel: list[int]  # per wheelset, 0-based
    sander_wheelset: list[int]  # per sander, 0-based
    # Live read-only views (per wheelset unless noted):
    angular_speed: FloatArray  # [rad/s]
    friction_torque: FloatArray  # [N·m]
    creepage: FloatArray
    wheel_rail_force: FloatArray  # [N]
    force_per_load: FloatArray
    adhesion: FloatArray  # incoming μ0, sand included
    wheel_load: FloatArray  # [N]
    wsp_slide: FloatArray
    friction_brake_demand: FloatArray  # [N]
    dynamic_brake_demand: FloatArray  # [N]
    wsp_releasing: BoolArray  # per WSP channel
    sanding_request: BoolArray  # per WSP channel
    sander_laying: BoolArray  # per sander

class StudyResult:
    """A study's tables as DataFrames."""
    name: str
    runs: pandas.DataFrame  # runs.csv
    statistics: pandas.DataFrame  # statistics.csv
    overrun: Optional[pandas.DataFrame]  # overrun.csv, with overrun_limit

def study(study: Union[str, os.PathLike[str]], threads: Optional[int] = None, samples: Optional[int] = None,
          seed: Optional[int] = None) -> StudyResult: ...
class CompareResult:
    """A compare study's tables as DataFrames and its verdict."""
    name: str
    runs: pandas.DataFrame  # runs.csv
    comparison: pandas.DataFrame  # comparison.csv
    verdict: str  # verdict.txt

def compare(study: Union[str, os.PathLike[str]], threads: Optional[int] = None, samples: Optional[int] = None,
            seed: Optional[int] = None) -> CompareResult: ...
def load(scenario: ScenarioLike = None, outputs: Optional[Iterable[str]] = None) -> Scenario: ...
def run(scenario: ScenarioLike = None, outputs: Optional[Iterable[str]] = None) -> Result: ...
def run_many(scenarios: Iterable[ScenarioLike], threads: Optional[int] = None,
             outputs: Optional[Iterable[str]] = None) -> list[Result]: ...
def params() -> list[dict[str, str]]: ...
def presets() -> list[str]: ...
def library() -> list[str]: ...
