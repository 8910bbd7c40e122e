"""Every spelling of a scenario compiles to the same run; bad input raises
ScenarioError with the CLI's message and the key path."""

import json
import pathlib
import subprocess
import tomllib

import numpy as np
import pytest

import labrador
from conftest import LIBRARY_DIR

SCENARIO = LIBRARY_DIR / "class158-leaf-patch.toml"


def test_file_text_dict_and_name_give_the_same_run():
    text = SCENARIO.read_text(encoding="utf-8")
    scenarios = [labrador.load(SCENARIO), labrador.load(str(SCENARIO)), labrador.load(text),
                 labrador.load(tomllib.loads(text)), labrador.load("class158-leaf-patch")]
    assert len({s.resolved_json() for s in scenarios}) == 1
    results = [labrador.run(s) for s in scenarios]
    for r in results[1:]:
        assert r.summary == results[0].summary
        assert np.array_equal(r.samples, results[0].samples)


def test_outputs_replace_the_recorded_signals():
    result = labrador.run(SCENARIO, outputs=["speed", "ws1.creepage"])
    assert [s["name"] for s in result.signals] == ["time", "speed", "ws1.creepage"]
    assert result.samples.shape[1] == 3
    assert result.summary.stopping_distance_m == labrador.run(SCENARIO).summary.stopping_distance_m


def test_bad_toml_text_names_key_and_line():
    with pytest.raises(labrador.ScenarioError) as caught:
        labrador.run("[train]\npreset = \"class153\"\n[simulation]\ntime_step = -0.001\n")
    problem = caught.value.problems[0]
    assert problem["key"] == "simulation.time_step"
    assert problem["line"] == 4
    assert str(caught.value).startswith("<string>:4:")
    assert isinstance(caught.value, ValueError)


def test_unknown_key_in_dict_names_its_path():
    with pytest.raises(labrador.ScenarioError) as caught:
        labrador.run({"train": {"preset": "class153"}, "simulation": {"time_stepp": 0.001}})
    assert [p["key"] for p in caught.value.problems] == ["simulation.time_stepp"]


def test_bad_output_pattern_names_its_index():
    with pytest.raises(labrador.ScenarioError) as caught:
        labrador.run(SCENARIO, outputs=["speed", "no_such_signal"])
    assert caught.value.problems[0]["key"] == "simulation.outputs[1]"


def test_message_is_the_clis(cli, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[train]\npreset = \"class153\"\n[simulation]\ntime_step = -0.001\nno_such_key = 1\n",
                   encoding="utf-8")
    cli_run = subprocess.run([cli, "run", "-q", "-o", str(tmp_path / "out"), str(bad)], capture_output=True, text=True)
    assert cli_run.returncode == 2
    with pytest.raises(labrador.ScenarioError) as caught:
        labrador.load(bad)
    assert cli_run.stderr == str(caught.value) + "\n"
    assert len(caught.value.problems) == 2


def test_missing_file_is_a_scenario_error():
    with pytest.raises(labrador.ScenarioError):
        labrador.load(pathlib.Path("no/such/file.toml"))


def test_wrong_type_is_a_type_error():
    with pytest.raises(TypeError):
        labrador.load(42)


def test_unknown_library_name_is_a_scenario_error():
    with pytest.raises(labrador.ScenarioError):
        labrador._labrador.load_library("no-such-scenario")


def test_warnings_reach_the_summary_as_in_the_cli(cli, tmp_path):
    # A bare number above the train's top speed is warned about, not refused.
    text = '[train]\npreset = "class158-tare"\n[environment]\ninitial_speed = 75\n'
    path = tmp_path / "bare-speed.toml"
    path.write_text(text, encoding="utf-8")
    with pytest.warns(labrador.ScenarioWarning):
        warnings = labrador.run(path).summary_dict["warnings"]
    assert len(warnings) == 1 and warnings[0]["key"] == "environment.initial_speed"
    subprocess.run([cli, "run", str(path), "-q", "-o", str(tmp_path / "out")], check=True)
    assert json.loads((tmp_path / "out" / "summary.json").read_text())["warnings"] == warnings


def test_warnings_are_issued_as_scenario_warnings():
    text = '[train]\npreset = "class158-tare"\n[environment]\ninitial_speed = 75\n'
    with pytest.warns(labrador.ScenarioWarning, match="environment.initial_speed") as caught:
        result = labrador.run(text)
    assert issubclass(labrador.ScenarioWarning, UserWarning)
    assert [str(w.message) for w in caught if w.category is labrador.ScenarioWarning] == \
        [w["message"] for w in result.summary_dict["warnings"]]
