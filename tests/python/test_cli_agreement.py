"""The Python module gives what `labrador run` writes, bit for bit."""

import csv

import numpy as np
import pytest

import labrador
from conftest import library_files, read_summary


def test_default_scenario_summary_equals_summary_json(cli_outputs):
    cli, name, _ = read_summary(cli_outputs / "default")
    result = labrador.run()
    assert result.name == name
    assert result.summary.stopping_distance_m == cli["stopping_distance_m"]
    assert result.summary.to_dict() == cli


@pytest.mark.parametrize("path", library_files(), ids=lambda p: p.stem)
def test_library_scenario_stopping_distance_equals_cli(cli_outputs, path):
    cli, name, source = read_summary(cli_outputs / "library" / path.stem)
    by_file = labrador.run(path)
    by_name = labrador.run(path.stem)
    assert (by_file.name, by_file.source) == (name, source)
    assert by_file.summary.stopping_distance_m == cli["stopping_distance_m"]
    assert by_file.summary.to_dict() == cli
    assert by_name.summary.to_dict() == cli


def test_time_series_equals_timeseries_csv(cli_outputs):
    result = labrador.run()
    with open(cli_outputs / "default" / "timeseries.csv", encoding="utf-8") as f:
        header = f.readline().rstrip("\n")
        table = np.loadtxt(f, delimiter=",", ndmin=2)
    assert header == ",".join(f"{s['name']} [{s['unit']}]" for s in result.signals)
    # The CSV holds each value's shortest round-trip text, so parsing it gives the same doubles.
    assert np.array_equal(table, result.samples)


def test_events_equal_events_csv(cli_outputs):
    result = labrador.run("class158-low-adhesion-wsp")
    with open(cli_outputs / "library" / "class158-low-adhesion-wsp" / "events.csv", encoding="utf-8") as f:
        rows = list(csv.reader(f))[1:]
    assert rows, "the scenario is expected to have WSP events"
    assert [[float(r[0]), float(r[1]), r[2], r[3], int(r[4]), int(r[5])] for r in rows] == [
        [e["time"], e["position"], e["event"], e["subject"], e["number"], e["vehicle"]] for e in result.events
    ]
