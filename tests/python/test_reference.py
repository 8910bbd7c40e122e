"""params(), presets() and library() list what the CLI and scenario files can name."""

import json
import subprocess

import labrador


def test_params_is_labrador_params_json(cli):
    listed = subprocess.run([cli, "params", "--json"], capture_output=True, text=True, check=True).stdout
    assert labrador.params() == json.loads(listed)
    assert {"key", "kind", "unit", "default", "meaning", "source"} <= labrador.params()[0].keys()


def test_presets_load():
    assert "class158-tare" in labrador.presets()
    for preset in labrador.presets():
        labrador.load({"train": {"preset": preset}})


def test_every_library_scenario_loads():
    names = labrador.library()
    assert "default" in names and "t1107-none" in names
    assert not any(n.startswith("presets/") for n in names)
    for name in names:
        # As `labrador run NAME` says: the file under scenarios/ it was built from.
        source = labrador.load(name).source
        assert source.startswith("scenarios/") and source.endswith(f"/{name.split('/')[-1]}.toml (built in)")
