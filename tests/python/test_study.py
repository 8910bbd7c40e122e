"""labrador.study: the studies layer from Python, as `labrador study` runs it."""

import json

import pandas

import labrador

GRID = """
name = "two patches"
base = "class158-leaf-patch"
kind = "grid"
[[vary]]
key = "environment.adhesion[1].mu0"
values = [0.03, 0.08]
"""


def test_grid_runs_equal_single_runs():
    result = labrador.study(GRID, threads=2)
    assert list(result.runs["run"]) == [1, 2]
    assert list(result.runs["environment.adhesion[1].mu0"]) == [0.03, 0.08]
    base = labrador.load("library/class158-leaf-patch")
    for row, mu0 in zip(result.runs.itertuples(), [0.03, 0.08]):
        scenario = json.loads(base.resolved_json())
        scenario["environment"]["adhesion"][1]["mu0"] = mu0
        # runs.csv writes the shortest decimal that reads back exactly.
        assert row.stopping_distance_m == labrador.run(scenario).summary.stopping_distance_m
    # Less adhesion on the patch, a longer stop.
    assert result.runs["stopping_distance_m"][0] > result.runs["stopping_distance_m"][1]


def test_monte_carlo_statistics_and_threads():
    one = labrador.study("studies/autumn-monte-carlo", threads=1, samples=6)
    two = labrador.study("studies/autumn-monte-carlo", threads=2, samples=6)
    assert len(one.runs) == 6
    pandas.testing.assert_frame_equal(one.runs, two.runs)
    stats = one.statistics.set_index("measure")
    assert stats.loc["stopping_distance_m", "count"] == 6
    assert abs(stats.loc["stopping_distance_m", "mean"] - one.runs["stopping_distance_m"].mean()) < 1e-6
    assert one.overrun is not None  # the file sets overrun_limit


def test_file_and_text_give_the_same_study(tmp_path):
    path = tmp_path / "grid.toml"
    path.write_text(GRID, encoding="utf-8")
    from_text = labrador.study(GRID, threads=1)
    for study in (path, str(path)):
        pandas.testing.assert_frame_equal(labrador.study(study, threads=1).runs, from_text.runs)
